# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-usbl-surface-longest"
navtune_version: 0.1.0
input_hash: "e680d52f1c3f6845"
study: "tuning/studies/paper-imu-usbl-surface-longest.yaml"
filter: "filter.yaml"
period: 33.75
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 100
  evaluations: 607
objective:
  training_before: 0.026703264706611718
  training_after: 0.026482429385735938
validation_mse:
  configured: {x: 1.7497670391111444, y: 1.2123370525238446, z: 4.960963267294451e-10, roll: 9.645857364455217e-09, pitch: 9.694816572364416e-09, yaw: 9.604649722998766e-09}
  tuned: {x: 0.018473446432551402, y: 0.015755652229478383, z: 0.27745017483304113, roll: 4.242479396823087e-09, pitch: 6.928396669524244e-06, yaw: 3.4766874458159266e-07}
  tuned_ci95: {x: 0.0027598192824684715, y: 0.002443287390530558, z: 2.9421246665172573e-06, roll: 4.472219138556397e-11, pitch: 4.9937357879026755e-08, yaw: 1.3473918681017698e-10}
period_search:
  method: grid
  target_horizontal_mse: 0.05
  candidates:
    - {period: 2, horizontal_upper: 0.0106326136072387, feasible: true}
    - {period: 5, horizontal_upper: 0.0038336578721497863, feasible: true}
    - {period: 10, horizontal_upper: 0.007500920592012894, feasible: true}
    - {period: 15, horizontal_upper: 0.013235463433105448, feasible: true}
    - {period: 20, horizontal_upper: 0.016660228825565882, feasible: true}
    - {period: 30, horizontal_upper: 0.034793365959922246, feasible: true}
    - {period: 45, horizontal_upper: 0.10626070950334242, feasible: false}
    - {period: 64, horizontal_upper: 0.23582433980256196, feasible: false}
    - {period: 37.5, horizontal_upper: 0.052996878163531054, feasible: false}
    - {period: 33.75, horizontal_upper: 0.03774137195924998, feasible: true}
    - {period: 35.625, horizontal_upper: 0.05749815768365794, feasible: false}
values:
  "Q.ax": 41.00240460351203
  "Q.ay": 1.0000069658884618e-08
  "Q.az": 4.431808692759502e-06
  "Q.pitch": 2.773170228671298e-08
  "Q.roll": 42.173592643369794
  "Q.vpitch": 0.0017502081193779555
  "Q.vroll": 0.0017506374873021856
  "Q.vx": 4.126057624267846e-08
  "Q.vy": 0.014058308342109475
  "Q.vyaw": 0.00130448618284358
  "Q.vz": 8.555695798856972e-06
  "Q.x": 1.0652586765303826e-06
  "Q.y": 1.3585707768000784e-06
  "Q.yaw": 2.2763245667151365e-08
  "Q.z": 0.009223818459065766
  "R.imu0.angular_velocity": 0.45723305908371237
  "R.imu0.linear_acceleration": 9999.743499796215
  "R.imu0.orientation": 9594.886302020746
  "R.pose0": 86.29943222649872
  "R.pose1": 9999.902016864977
  "R.pose2": 0.012995469119615738
