# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-usbl-surface-longest"
navtune_version: 0.1.0
input_hash: "410e5d231554b763"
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
  iterations: 100
  evaluations: 424
objective:
  training_before: 0.037334849628718476
  training_after: 0.006838465828463902
validation_mse:
  configured: {x: 1.4030511349411978, y: 0.9958059506111615, z: 5.016994167670565e-10, roll: 9.645857472295693e-09, pitch: 9.694815945765861e-09, yaw: 9.604637089254337e-09}
  tuned: {x: 0.0034155042192721983, y: 0.004468600546481687, z: 1.4408116576414277e-07, roll: 9.959374709228767e-09, pitch: 6.915132107407993e-11, yaw: 8.568563172661812e-09}
  tuned_ci95: {x: 0.0004371781271529208, y: 0.0004833519894990634, z: 4.390246480440486e-13, roll: 8.886337874663056e-11, pitch: 4.361706601932175e-12, yaw: 7.674553796615734e-11}
period_search:
  method: bisection
  target_horizontal_mse: 0.05
  candidates:
    - {period: 2, horizontal_upper: 0.0106326136072387, feasible: true}
    - {period: 64, horizontal_upper: 0.45412977113296427, feasible: false}
    - {period: 33, horizontal_upper: 0.424382771813182, feasible: false}
    - {period: 17.5, horizontal_upper: 0.22619076298175528, feasible: false}
    - {period: 9.75, horizontal_upper: 0.20379553577313939, feasible: false}
    - {period: 5.875, horizontal_upper: 0.08768131352067493, feasible: false}
    - {period: 3.938, horizontal_upper: 0.008418652202395566, feasible: true}
values:
  "Q.ax": 0.009239043341410597
  "Q.ay": 1.0008550040939598e-08
  "Q.az": 0.0018109377634732016
  "Q.pitch": 1.645112765666467e-06
  "Q.roll": 99.49847825326206
  "Q.vpitch": 0.0010589733511549597
  "Q.vroll": 0.0010589712721392741
  "Q.vx": 6.304570973857804e-06
  "Q.vy": 2.691571288714499
  "Q.vyaw": 0.0010317244131551628
  "Q.vz": 1.874017391061601e-07
  "Q.x": 0.626384739820205
  "Q.y": 2.182228689915194e-06
  "Q.yaw": 0.1188967936373209
  "Q.z": 0.0001286643731302297
  "R.imu0.angular_velocity": 4.192654539676034
  "R.imu0.linear_acceleration": 10000.00000000001
  "R.imu0.orientation": 2.0183650319080577
  "R.pose0": 0.0010000218086081124
  "R.pose1": 9999.977967518133
  "R.pose2": 1983.2917258289215
