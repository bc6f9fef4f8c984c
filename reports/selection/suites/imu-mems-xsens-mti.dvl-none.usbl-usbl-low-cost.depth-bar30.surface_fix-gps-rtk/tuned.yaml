# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 80
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 5.585348715551087, converged: false, iterations: 20, evaluations: 80, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -5.286817292964004e-06, at_first_optimum: -1.2080935336115666e-05, frozen: false}
    "Q.y": {at_start: 5.300884318008106e-06, at_first_optimum: -4.481932764293644e-06, frozen: false}
    "Q.z": {at_start: -3.51707319779809e-05, at_first_optimum: 1.4217733520867935e-06, frozen: false}
    "Q.roll": {at_start: 1.4269464574542556e-06, at_first_optimum: 2.004047345044002e-06, frozen: false}
    "Q.pitch": {at_start: -5.230713844070425e-07, at_first_optimum: -8.510235315787794e-07, frozen: true}
    "Q.yaw": {at_start: -4.112030193665292e-08, at_first_optimum: -1.3069795045018793e-07, frozen: true}
    "Q.vx": {at_start: 0.039450841662649797, at_first_optimum: 0.0009233711042991128, frozen: false}
    "Q.vy": {at_start: 0.061456223668504666, at_first_optimum: 0.0007819596809824429, frozen: false}
    "Q.vz": {at_start: -4.4612081049879355e-06, at_first_optimum: 5.293564551248247e-06, frozen: false}
    "Q.vroll": {at_start: 1.2103919832838107e-14, at_first_optimum: 4.163413476744331e-14, frozen: true}
    "Q.vpitch": {at_start: -1.5624602303680057e-14, at_first_optimum: -1.142627922443794e-14, frozen: true}
    "Q.vyaw": {at_start: 2.1519588169356478e-16, at_first_optimum: 3.7493801087761234e-16, frozen: true}
    "Q.ax": {at_start: 3.979009454410609e-11, at_first_optimum: 9.167976703020717e-12, frozen: true}
    "Q.ay": {at_start: 2.4635889630660687e-11, at_first_optimum: 4.1943915547240276e-10, frozen: true}
    "Q.az": {at_start: 7.895619557028961e-13, at_first_optimum: -9.314582900572602e-12, frozen: true}
    "R.imu0.orientation": {at_start: -8.162513499025068e-07, at_first_optimum: -9.78618883964342e-07, frozen: true}
    "R.imu0.angular_velocity": {at_start: 4.0597360730305045e-15, at_first_optimum: -3.2629849269198914e-14, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 5.524808786754892e-09, at_first_optimum: 6.717143898840455e-09, frozen: true}
    "R.pose0": {at_start: -0.0005043360387319032, at_first_optimum: -2.358443105748619e-05, frozen: false}
    "R.pose1": {at_start: -0.10035853766842147, at_first_optimum: -0.0016629263765269291, frozen: false}
    "R.pose2": {at_start: -4.625842896556425e-06, at_first_optimum: -9.023290620621218e-06, frozen: false}
objective:
  training_before: 9.472219506475062
  training_after: 5.585348715551087
validation_mse:
  configured: {x: 4.910415589588974, y: 5.410658997662827, z: 0.0005018935212149449, roll: 2.4767380448915988e-05, pitch: 2.481049785913886e-05, yaw: 0.00044870650727026333}
  tuned: {x: 4.603449596005718, y: 3.7245965665355554, z: 0.00040829656121548917, roll: 2.4642604013530306e-05, pitch: 2.469624373846507e-05, yaw: 0.0004485951405244406}
  tuned_ci95: {x: 2.6679312909323905, y: 0.3261440763228585, z: 3.122227500806893e-06, roll: 9.653189453424939e-08, pitch: 1.1434925605330672e-07, yaw: 0.00023454839959907055}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [4.428296421933208, 4.177178844648377, 6.414122707320246, 1.6291464254452064, 4.563309373744096, 2.016314341995489, 14.335031616292088, 2.0576774432945193, 2.477240749516246, 3.9361780358676968]
  y: [3.631474235585897, 3.493023341793096, 3.65480298397191, 3.7402940610408937, 2.8513913301721563, 3.4328583759496434, 4.440926665842375, 3.7800950228246566, 3.8444639415990682, 4.376635706575865]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 11.157473127423017, feasible: false}
values:
  "Q.ax": 0.21332876045588384
  "Q.ay": 0.21332758606243193
  "Q.az": 0.21332886110251567
  "Q.pitch": 0.21543844979480767
  "Q.roll": 0.20835634905098244
  "Q.vpitch": 0.21332883687806425
  "Q.vroll": 0.21332883674823874
  "Q.vx": 0.004269395509374838
  "Q.vy": 0.04937116631890083
  "Q.vyaw": 0.21332883684943227
  "Q.vz": 0.0847030238767277
  "Q.x": 0.0018520485619612178
  "Q.y": 0.0011390059386582028
  "Q.yaw": 0.2137623005662785
  "Q.z": 0.001013141574276853
  "R.imu0.angular_velocity": 1.1114943012316387
  "R.imu0.linear_acceleration": 1.1115493898857796
  "R.imu0.orientation": 1.1241287022801318
  "R.pose0": 2.138243937208652
  "R.pose1": 5.91816151172403
  "R.pose2": 20.920261363067166
