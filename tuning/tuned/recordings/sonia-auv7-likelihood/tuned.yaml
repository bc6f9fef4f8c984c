# A filter tuned on recordings by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned-recording/1
name: "sonia-auv7-likelihood"
navtune_version: 0.1.0
input_hash: "e0f6ad0b77599919"
study: "tuning/studies/sonia-auv7-likelihood.yaml"
filter: "filter.yaml"
recordings:
  mapping: "../../configs/recordings/sonia-auv7.yaml"
  train: ["../../tests/data/recordings/y10_2017-11-18-22-52-01.bag"]
  validate: ["../../tests/data/recordings/x15_2017-11-18-22-17-01.bag"]
  topics:
    "depth": "/provider_dvl/dvl_pressure"
    "dvl": "/provider_dvl/dvl_twist"
    "imu": "/provider_imu/imu"
optimizer:
  name: ipopt
  status: "Ipopt: optimal solution found"
  success: true
  iterations: 40
  evaluations: 170
objective:
  kind: innovation_nll
  training_before: 28.006600665553414
  training_after: -5.420070748064056
held_out:
  - recording: "../../tests/data/recordings/x15_2017-11-18-22-17-01.bag"
    window: [0, 8.080141544342041]
    configured:
      nll: 73.14783795407567
      corrections: 2554
      nis:
        "imu0.orientation": {mean: 0.000907995861790371, dof: 3, updates: 808, rejected: 0}
        "imu0.angular_velocity": {mean: 2.20331232017468, dof: 3, updates: 809, rejected: 0}
        "imu0.linear_acceleration": {mean: 424.3318108082074, dof: 3, updates: 809, rejected: 0}
        "twist0": {mean: 1172.5431253678332, dof: 3, updates: 64, rejected: 0}
        "pose0": {mean: 1.2263620234565253, dof: 1, updates: 64, rejected: 0}
    tuned:
      nll: 0.21064365677143893
      corrections: 2554
      nis:
        "imu0.orientation": {mean: 0.10977329285336199, dof: 3, updates: 808, rejected: 0}
        "imu0.angular_velocity": {mean: 2.9858372249815472, dof: 3, updates: 809, rejected: 0}
        "imu0.linear_acceleration": {mean: 54.02863183849249, dof: 3, updates: 809, rejected: 0}
        "twist0": {mean: 4.865393108921404, dof: 3, updates: 64, rejected: 0}
        "pose0": {mean: 0.5399551838404217, dof: 1, updates: 64, rejected: 0}
values:
  "Q.x": 0.04773625167735978
  "Q.y": 0.04773625167735978
  "Q.z": 0.1256085421247529
  "Q.roll": 1.3238506691804405e-06
  "Q.pitch": 1.0171970816238524e-05
  "Q.yaw": 5.317953113457036e-05
  "Q.vx": 0.7084992515608947
  "Q.vy": 0.2172414792713744
  "Q.vz": 10.000000000000002
  "Q.vroll": 0.004257568817998095
  "Q.vpitch": 0.006496026544862521
  "Q.vyaw": 0.004295748667531459
  "Q.ax": 0.20144070343503678
  "Q.ay": 0.13862634410520086
  "Q.az": 10.000000000000002
