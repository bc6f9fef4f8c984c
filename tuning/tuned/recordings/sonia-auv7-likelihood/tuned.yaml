# A filter tuned on recordings by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned-recording/1
name: "sonia-auv7-likelihood"
navtune_version: 0.1.0
input_hash: "99973f43ac1b77da"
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
  converged: true
  iterations: 214
  evaluations: 2125
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: -8.089572097938179, converged: true, iterations: 214, evaluations: 2125, status: "Ipopt: optimal solution found"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.001345722311937822, at_first_optimum: -8.198532460041794e-09, frozen: false}
    "Q.roll": {at_start: 5.280500490081416e-06, at_first_optimum: 3.2602268427800987e-10, frozen: false}
    "Q.pitch": {at_start: 7.634682359285259e-07, at_first_optimum: 4.793277520934532e-11, frozen: true}
    "Q.yaw": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.vx": {at_start: 0.0020696079737136477, at_first_optimum: -3.718374749720834e-09, frozen: false}
    "Q.vy": {at_start: 0.002101429012076592, at_first_optimum: -1.0407757130791965e-08, frozen: false}
    "Q.vz": {at_start: 0.0022279580033221953, at_first_optimum: -4.0125445538393634e-09, frozen: false}
    "Q.vroll": {at_start: 0.004416895249692201, at_first_optimum: 2.4698151160385132e-08, frozen: false}
    "Q.vpitch": {at_start: 0.0028257383472196826, at_first_optimum: -1.3545366116706222e-08, frozen: false}
    "Q.vyaw": {at_start: 0.007187833814446746, at_first_optimum: 1.2027545907448162e-08, frozen: false}
    "Q.ax": {at_start: 0.0002601528741949463, at_first_optimum: -3.855457438886211e-09, frozen: false}
    "Q.ay": {at_start: 0.0005148715188181571, at_first_optimum: -2.3767896067263415e-09, frozen: false}
    "Q.az": {at_start: -0.0028171434358946782, at_first_optimum: -4.440405966459952e-09, frozen: false}
objective:
  kind: innovation_nll
  training_before: -7.879866671778298
  training_after: -8.089572097938179
held_out:
  - recording: "../../tests/data/recordings/x15_2017-11-18-22-17-01.bag"
    window: [0, 8.080141544342041]
    configured:
      nll: -8.394190098214771
      corrections: 1745
      nis:
        "imu0.angular_velocity": {mean: 2.1583528078118612, dof: 3, updates: 808, rejected: 0}
        "imu0.linear_acceleration": {mean: 0.6147129267118336, dof: 3, updates: 809, rejected: 0}
        "twist0": {mean: 0.06566740269560842, dof: 3, updates: 64, rejected: 0}
        "pose0": {mean: 1.1782871743236087, dof: 1, updates: 64, rejected: 0}
    tuned:
      nll: -8.515584647226259
      corrections: 1745
      nis:
        "imu0.angular_velocity": {mean: 2.952503754762985, dof: 3, updates: 808, rejected: 0}
        "imu0.linear_acceleration": {mean: 0.8066951596005242, dof: 3, updates: 809, rejected: 0}
        "twist0": {mean: 2.3363115974785806, dof: 3, updates: 64, rejected: 0}
        "pose0": {mean: 0.7147589191025887, dof: 1, updates: 64, rejected: 0}
values:
  "Q.x": 0.03560503973172267
  "Q.y": 0.03560503973172267
  "Q.z": 0.0996135019897311
  "Q.roll": 1.9017581378647648e-06
  "Q.pitch": 3.272931231042253e-06
  "Q.yaw": 0.04158972694145786
  "Q.vx": 0.0005076328550635037
  "Q.vy": 0.00033044687405310016
  "Q.vz": 9.541367802921592e-05
  "Q.vroll": 0.004139351306190706
  "Q.vpitch": 0.0061369550264603724
  "Q.vyaw": 0.004309040205330352
  "Q.ax": 0.006169845327910736
  "Q.ay": 0.002165253172948317
  "Q.az": 0.060747205531162835
