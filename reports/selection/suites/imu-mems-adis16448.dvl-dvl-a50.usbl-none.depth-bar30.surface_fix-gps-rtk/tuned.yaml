# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk"
filter: "filter.yaml"
period: 1800
seeds:
  training: [101, 102]
  validation: {first: 1001, count: 10}
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 20
  evaluations: 43
objective:
  training_before: 182.9953105981341
  training_after: 139.49126943146217
validation_mse:
  configured: {x: 25.207957135664238, y: 927.1407704064379, z: 0.00019469994619514963, roll: 9.672132477472789e-05, pitch: 9.688350740701652e-05, yaw: 0.007814200241999279}
  tuned: {x: 87.05835252146376, y: 927.3827184646796, z: 0.0008604044852071688, roll: 8.221948838331759e-05, pitch: 8.15091234394379e-05, yaw: 0.00781321580584388}
  tuned_ci95: {x: 151.18277880697124, y: 708.3778349927906, z: 5.951340900338698e-06, roll: 3.222318813155712e-07, pitch: 3.861769494657465e-07, yaw: 0.004203863478429216}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [1.3198485386617476, 35.65540464986897, 20.47397920402616, 31.120241135791346, 685.4752418998047, 6.606252378486825, 70.42678721640472, 1.2959488942673287, 3.63365874216466, 14.576162555161075]
  y: [142.82189940408287, 41.790568857277854, 565.9474083003447, 1603.1966154051418, 659.5919670449231, 2882.3583117994945, 8.690883863248938, 37.648905845834186, 1996.0470048846225, 1335.7336192418254]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 1719.225122365271, feasible: false}
values:
  "Q.ax": 0.12894928850388862
  "Q.ay": 1.1214852194173772
  "Q.az": 0.1751623026832135
  "Q.pitch": 0.08232168061125723
  "Q.roll": 0.08769531963362279
  "Q.vpitch": 0.17517533052528372
  "Q.vroll": 0.1760700925789989
  "Q.vx": 30.45038317507035
  "Q.vy": 0.0006220498946339191
  "Q.vyaw": 0.1759851253511841
  "Q.vz": 99.99668589582858
  "Q.x": 0.002337662650513913
  "Q.y": 0.14310290566621936
  "Q.yaw": 0.4581704240461913
  "Q.z": 0.0008965897146541573
  "R.imu0.angular_velocity": 1.1723547017905813
  "R.imu0.linear_acceleration": 0.29376062126820907
  "R.imu0.orientation": 2.085553558603938
  "R.pose0": 8.202192091080166
  "R.pose2": 0.001459232005711817
  "R.twist0": 0.0010000006353348555
