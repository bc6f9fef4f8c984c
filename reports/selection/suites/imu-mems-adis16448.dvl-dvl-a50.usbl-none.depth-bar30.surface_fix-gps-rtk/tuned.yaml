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
  converged: false
  iterations: 20
  evaluations: 43
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 139.49126943146217, converged: false, iterations: 20, evaluations: 43, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -9.010566440682215e-05, at_first_optimum: -1.1132661611802179e-09, frozen: false}
    "Q.y": {at_start: -0.0007628034013635517, at_first_optimum: -1.813683763189395e-07, frozen: false}
    "Q.z": {at_start: -0.015141243156512978, at_first_optimum: -6.076564443575238e-07, frozen: false}
    "Q.roll": {at_start: 0.0018241841804944026, at_first_optimum: 2.2931266838023053e-05, frozen: false}
    "Q.pitch": {at_start: 0.00026602136817653876, at_first_optimum: 7.460237314024082e-05, frozen: false}
    "Q.yaw": {at_start: -6.314137007712006e-06, at_first_optimum: -5.010568303506308e-06, frozen: false}
    "Q.vx": {at_start: 0.009939891256841199, at_first_optimum: 0.001538710175237824, frozen: false}
    "Q.vy": {at_start: 0.22244222913400227, at_first_optimum: 1.3666871635948607e-05, frozen: false}
    "Q.vz": {at_start: -0.011560439895913013, at_first_optimum: -0.0037880045725001395, frozen: false}
    "Q.vroll": {at_start: -1.7406460210950354e-08, at_first_optimum: -4.025021013686176e-08, frozen: true}
    "Q.vpitch": {at_start: 2.1419685650353524e-09, at_first_optimum: -2.405284276941969e-09, frozen: true}
    "Q.vyaw": {at_start: -1.6365780677496218e-08, at_first_optimum: -3.6876416259835356e-08, frozen: true}
    "Q.ax": {at_start: 1.848742986429446e-06, at_first_optimum: 6.037708755247475e-07, frozen: false}
    "Q.ay": {at_start: -1.514778827937552e-05, at_first_optimum: -1.372111572501381e-06, frozen: false}
    "Q.az": {at_start: 1.8525462041083628e-07, at_first_optimum: -5.997099001122683e-09, frozen: true}
    "R.imu0.orientation": {at_start: -0.002409516236310302, at_first_optimum: -9.800573965164652e-05, frozen: false}
    "R.imu0.angular_velocity": {at_start: 3.164650232675069e-08, at_first_optimum: 7.953514958857677e-08, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 1.3206328992284631e-05, at_first_optimum: -3.859369937971651e-06, frozen: false}
    "R.pose0": {at_start: -0.20677994022866109, at_first_optimum: 0.0022435444643798216, frozen: false}
    "R.twist0": {at_start: -1.7305997228438983e-06, at_first_optimum: 2.7959503447482747e-06, frozen: false}
    "R.pose2": {at_start: 0.0022796747270404038, at_first_optimum: 1.9362108896236388e-07, frozen: false}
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
