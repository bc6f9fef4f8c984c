# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f93f8ba3046f3e0e"
study: "configs/selection/default.yaml"
filter: "filter.yaml"
period: none
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 60
  evaluations: 235
objective:
  training_before: 0.015740080806107854
  training_after: 0.00039148489316631055
validation_mse:
  configured: {x: 0.012859371214636584, y: 0.013445024661594352, z: 0.0001658316212528629, roll: 9.645823633586826e-05, pitch: 9.695035354922157e-05, yaw: 9.604608470287164e-05}
  tuned: {x: 0.000988059260783361, y: 0.0008485626660940567, z: 5.474938422623428e-05, roll: 4.512997748198247e-05, pitch: 3.64201944769779e-05, yaw: 3.401609053273306e-05}
  tuned_ci95: {x: 0.00044270866665917734, y: 0.0004027704100335727, z: 4.081124393203584e-06, roll: 4.754608174792307e-07, pitch: 2.1000239269819936e-05, yaw: 1.8848952211774697e-05}
values:
  "Q.ax": 4.172533656825537
  "Q.ay": 34.85639140978338
  "Q.az": 0.19600884893386689
  "Q.pitch": 6.971281092428569e-05
  "Q.roll": 0.08476746291322028
  "Q.vpitch": 0.30186813862147027
  "Q.vroll": 0.18469869821794963
  "Q.vx": 0.00011357776875548994
  "Q.vy": 0.0005943739799547237
  "Q.vyaw": 0.1842908479258392
  "Q.vz": 61.44675402307331
  "Q.x": 0.0009999999952913091
  "Q.y": 0.0009999999952913091
  "Q.yaw": 0.00011094016875286249
  "Q.z": 0.003968066099442399
  "R.imu0.angular_velocity": 1.167530947359264
  "R.imu0.linear_acceleration": 65.51998519825312
  "R.imu0.orientation": 16.468433914219137
  "R.pose0": 1234.8709869474594
  "R.twist0": 0.5227760012883935
