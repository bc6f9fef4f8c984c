# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-usbl-surface-longest"
navtune_version: 0.1.0
input_hash: "22dbef7c13850bed"
study: "tuning/studies/paper-imu-usbl-surface-longest.yaml"
filter: "filter.yaml"
period: 3.938
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 60
  evaluations: 248
objective:
  training_before: 0.037334849628718476
  training_after: 0.03354943200193243
validation_mse:
  configured: {x: 1.4030511349411978, y: 0.9958059506111615, z: 5.016994167670565e-10, roll: 9.645857472295693e-09, pitch: 9.694815945765861e-09, yaw: 9.604637089254337e-09}
  tuned: {x: 0.017109256185235726, y: 0.01688061422036235, z: 1.6019089019971556e-09, roll: 9.934289985375064e-09, pitch: 9.712214205043474e-09, yaw: 9.643322396898075e-09}
  tuned_ci95: {x: 0.0022556984105627136, y: 0.001505346766538909, z: 4.756059266505939e-13, roll: 8.865742514519363e-11, pitch: 1.151804139989798e-10, yaw: 8.427344114884307e-11}
period_search:
  method: bisection
  target_horizontal_mse: 0.05
  candidates:
    - {period: 2, horizontal_upper: 0.0106326136072387, feasible: true}
    - {period: 64, horizontal_upper: 0.45412914879140226, feasible: false}
    - {period: 33, horizontal_upper: 0.42453343587315445, feasible: false}
    - {period: 17.5, horizontal_upper: 0.22607742951057744, feasible: false}
    - {period: 9.75, horizontal_upper: 0.20480700042741998, feasible: false}
    - {period: 5.875, horizontal_upper: 0.08789186387817435, feasible: false}
    - {period: 3.938, horizontal_upper: 0.0372653984547597, feasible: true}
values:
  "Q.ax": 0.001432355879264615
  "Q.ay": 0.04652434872032202
  "Q.az": 0.04638236168627178
  "Q.pitch": 0.06583705217872132
  "Q.roll": 0.7555340771461683
  "Q.vpitch": 0.046752372431896005
  "Q.vroll": 0.04675131373304424
  "Q.vx": 9.999999999999982e-09
  "Q.vy": 20.354909041276105
  "Q.vyaw": 0.04675028333020022
  "Q.vz": 2.8984966476247874e-05
  "Q.x": 5.458970000653669e-08
  "Q.y": 1.4804237605903844e-08
  "Q.yaw": 0.07116175577055484
  "Q.z": 1.0928546266476918e-08
  "R.imu0.angular_velocity": 1.7685700555105066
  "R.imu0.linear_acceleration": 0.0023112126775946843
  "R.imu0.orientation": 0.20691096067294149
  "R.pose0": 0.0010000000000000002
  "R.pose1": 10000.00000000001
  "R.pose2": 753.9929508265783
