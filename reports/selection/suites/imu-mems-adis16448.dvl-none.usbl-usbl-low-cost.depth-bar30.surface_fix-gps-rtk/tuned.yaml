# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 91
objective:
  training_before: 10.275887349002073
  training_after: 10.098097411772644
validation_mse:
  configured: {x: 5.411009869009887, y: 5.868589363424458, z: 0.0005327889283650928, roll: 9.672131547676643e-05, pitch: 9.688350584746862e-05, yaw: 0.007814200242735218}
  tuned: {x: 5.934975860008325, y: 5.875171106338314, z: 0.0005103675146036468, roll: 9.586193377180263e-05, pitch: 9.661389037685775e-05, yaw: 0.007813830577883341}
  tuned_ci95: {x: 1.791247929238056, y: 0.5003593917585664, z: 0.00012226490237064852, roll: 3.755391893597384e-07, pitch: 4.4876393605523585e-07, yaw: 0.004203790938881133}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [5.9883564534612335, 4.729874700945022, 6.829637720566012, 3.8467022508035185, 6.419641992911725, 4.490176460147674, 12.485568413231555, 4.046038133400727, 5.041364660329137, 5.472397814286648]
  y: [6.05090719423915, 5.268365446424416, 5.342609797384728, 5.70198242326834, 4.9992958271831425, 5.7507965572101485, 6.424453602059653, 6.108574685563808, 5.648368769770018, 7.456356760279736]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 13.759805912183403, feasible: false}
values:
  "Q.ax": 0.2699732725480165
  "Q.ay": 0.2699764814289688
  "Q.az": 0.2699797084811652
  "Q.pitch": 0.2868249901849957
  "Q.roll": 0.24262380172929163
  "Q.vpitch": 0.26997919357631456
  "Q.vroll": 0.26997918514438035
  "Q.vx": 0.19118741805920686
  "Q.vy": 0.627091160939493
  "Q.vyaw": 0.2699791903989261
  "Q.vz": 0.0605324508573313
  "Q.x": 0.0012683816139985678
  "Q.y": 0.0008613859315978596
  "Q.yaw": 0.27510436864339893
  "Q.z": 0.0006834575254441734
  "R.imu0.angular_velocity": 1.0335707733238608
  "R.imu0.linear_acceleration": 1.0335999160298253
  "R.imu0.orientation": 1.041525384251264
  "R.pose0": 2.664042011113602
  "R.pose1": 1.166129880717254
  "R.pose2": 1.209055323610683
