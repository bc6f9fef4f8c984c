# A filter tuned on recordings by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned-recording/1
name: "rl-test1-gps"
navtune_version: 0.1.0
input_hash: "0c80b523df8bdb45"
study: "tuning/studies/rl-test1-gps.yaml"
filter: "filter.yaml"
recordings:
  mapping: "../../configs/recordings/test1.yaml"
  train: ["../../tests/data/recordings/test1.bag"]
  split: {train_until: 0.6}
  reference: {sensor: "gps"}
  topics:
    "gps": "/fix"
    "imu": "/imu/data"
    "odom": "/husky_velocity_controller/odom"
optimizer:
  name: "nlopt:LN_BOBYQA"
  status: "NLopt: converged (relative objective tolerance reached)"
  success: true
  converged: true
  iterations: 107
  evaluations: 107
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 17.120693503783528, converged: true, iterations: 107, evaluations: 107, status: "NLopt: converged (relative objective tolerance reached)"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  note: "not applied: screening needs the exact gradient, which this optimiser does not use"
objective:
  kind: reference_mse
  training_before: 17.415968732837438
  training_after: 17.120693503783528
held_out:
  - recording: "../../tests/data/recordings/test1.bag, after the first 237.2 s"
    window: [237.2056543827057, 395.34275698661804]
    configured:
      nll: 17.483384154544225
      corrections: 15817
      reference: {samples: 396, horizontal_rms: 50.77068631753972, final_horizontal_error: 72.72038121695685}
      nis:
        "odom0.twist": {mean: 0.39089673482512066, dof: 3, updates: 1582, rejected: 0}
        "imu0.orientation": {mean: 0.0018449680286397932, dof: 3, updates: 4745, rejected: 0}
        "imu0.angular_velocity": {mean: 1.9978056188799933, dof: 2, updates: 4745, rejected: 0}
        "imu0.linear_acceleration": {mean: 163.81016825820336, dof: 3, updates: 4745, rejected: 0}
    tuned:
      nll: 15.9427445344125
      corrections: 15817
      reference: {samples: 396, horizontal_rms: 50.676416897875406, final_horizontal_error: 72.6237490063396}
      nis:
        "odom0.twist": {mean: 2.9378385126450564, dof: 3, updates: 1582, rejected: 0}
        "imu0.orientation": {mean: 0.0015094615405448176, dof: 3, updates: 4745, rejected: 0}
        "imu0.angular_velocity": {mean: 0.4643636129052565, dof: 2, updates: 4745, rejected: 0}
        "imu0.linear_acceleration": {mean: 141.6120798724724, dof: 3, updates: 4745, rejected: 0}
values:
  "Q.x": 0.08533728294533865
  "Q.y": 0.022306255090854307
  "Q.z": 0.008906279355888048
  "Q.roll": 3.0001029917312394
  "Q.pitch": 0.00014851882872586177
  "Q.yaw": 0.5793632567462024
  "Q.vx": 5.031401465801619
  "Q.vy": 1.0000000000000004e-06
  "Q.vz": 10.000000000000002
  "Q.vroll": 0.0009478194808498582
  "Q.vpitch": 0.1371622407285995
  "Q.vyaw": 0.050819290085918
  "Q.ax": 1.0000000000000004e-06
  "Q.ay": 10.000000000000002
  "Q.az": 0.00022061075421158377
