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
  status: "Ipopt: converged: stagnation (best objective improved by less than 1e-05 relative over the last 10 iterations)"
  success: true
  converged: true
  iterations: 36
  evaluations: 148
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: -5.420067325381364, converged: true, iterations: 36, evaluations: 148, status: "Ipopt: converged: stagnation (best objective improved by less than 1e-05 relative over the last 10 iterations)"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.0003803695345954102, at_first_optimum: -1.3404413185948103e-05, frozen: false}
    "Q.roll": {at_start: 0.0013556305145746284, at_first_optimum: -4.644441890458288e-07, frozen: false}
    "Q.pitch": {at_start: 0.0013555313907678268, at_first_optimum: -7.791751902038726e-06, frozen: false}
    "Q.yaw": {at_start: 0.0018633700779052734, at_first_optimum: -2.911676950724421e-06, frozen: false}
    "Q.vx": {at_start: -0.012195262793439151, at_first_optimum: -2.4398992131821948e-05, frozen: false}
    "Q.vy": {at_start: -0.003390033592738236, at_first_optimum: 2.1766115008478057e-05, frozen: false}
    "Q.vz": {at_start: -0.5241023249727124, at_first_optimum: -0.008427413244553858, frozen: false}
    "Q.vroll": {at_start: 0.0008253950844418886, at_first_optimum: 6.389027707605663e-06, frozen: false}
    "Q.vpitch": {at_start: 0.0004962130609098939, at_first_optimum: -7.081287362422504e-06, frozen: false}
    "Q.vyaw": {at_start: 0.0013838461012812022, at_first_optimum: -2.1702939865771073e-05, frozen: false}
    "Q.ax": {at_start: -0.006221658666553258, at_first_optimum: -6.7683214557788795e-06, frozen: false}
    "Q.ay": {at_start: -0.006247680300561631, at_first_optimum: -1.3034985047488698e-05, frozen: false}
    "Q.az": {at_start: -0.3449214956023392, at_first_optimum: -0.016365755728635117, frozen: false}
objective:
  kind: innovation_nll
  training_before: 28.006600665553414
  training_after: -5.420067325381364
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
      nll: 0.21057509817567435
      corrections: 2554
      nis:
        "imu0.orientation": {mean: 0.11014229565243397, dof: 3, updates: 808, rejected: 0}
        "imu0.angular_velocity": {mean: 2.987652488667475, dof: 3, updates: 809, rejected: 0}
        "imu0.linear_acceleration": {mean: 54.028949928588396, dof: 3, updates: 809, rejected: 0}
        "twist0": {mean: 4.865162561921133, dof: 3, updates: 64, rejected: 0}
        "pose0": {mean: 0.5431453099643176, dof: 1, updates: 64, rejected: 0}
values:
  "Q.x": 0.047735169091085036
  "Q.y": 0.047735169091085036
  "Q.z": 0.12481190198483297
  "Q.roll": 1.1542284327936687e-06
  "Q.pitch": 9.610908366165111e-06
  "Q.yaw": 5.2832992073101185e-05
  "Q.vx": 0.7012653036938281
  "Q.vy": 0.2192426107175963
  "Q.vz": 10.000000000000002
  "Q.vroll": 0.0042625848507031475
  "Q.vpitch": 0.006487882897723603
  "Q.vyaw": 0.004272203209004721
  "Q.ax": 0.20121236097447553
  "Q.ay": 0.13828468429087853
  "Q.az": 10.000000000000002
