# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 91
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 0.6982475085492933, converged: false, iterations: 20, evaluations: 91, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0.0168194525317501, at_first_optimum: 0.0006424885574809297, frozen: false}
    "Q.y": {at_start: 0.01119962056096895, at_first_optimum: 2.074664666773371e-05, frozen: false}
    "Q.z": {at_start: 1.3955847774068538e-05, at_first_optimum: -2.6100738875517083e-05, frozen: false}
    "Q.roll": {at_start: 9.174580714037239e-07, at_first_optimum: -5.310406072322717e-07, frozen: true}
    "Q.pitch": {at_start: 2.0559744337229737e-06, at_first_optimum: 0.0002742177374541181, frozen: false}
    "Q.yaw": {at_start: 2.631917230634527e-06, at_first_optimum: 0.0002675063972262836, frozen: false}
    "Q.vx": {at_start: 0.062321301072897926, at_first_optimum: 0.00014483771783186864, frozen: false}
    "Q.vy": {at_start: 0.05256675885143136, at_first_optimum: 0.0006640700539975256, frozen: false}
    "Q.vz": {at_start: -4.2139702088032484e-05, at_first_optimum: -6.94802874432633e-05, frozen: false}
    "Q.vroll": {at_start: 7.318076448157634e-12, at_first_optimum: 6.464108459037555e-11, frozen: true}
    "Q.vpitch": {at_start: -1.5362760882815468e-11, at_first_optimum: 4.358414813174929e-09, frozen: true}
    "Q.vyaw": {at_start: 1.508487067477861e-10, at_first_optimum: 9.160784761601994e-12, frozen: true}
    "Q.ax": {at_start: 9.883811643587174e-08, at_first_optimum: -7.752344613959321e-07, frozen: true}
    "Q.ay": {at_start: 1.9965812027630127e-08, at_first_optimum: -4.2840405583610203e-07, frozen: true}
    "Q.az": {at_start: -3.926970177726053e-12, at_first_optimum: 1.0381296449149977e-09, frozen: true}
    "R.imu0.orientation": {at_start: -4.5264611066842425e-06, at_first_optimum: -0.0005427343566485651, frozen: false}
    "R.imu0.angular_velocity": {at_start: -1.4279992893892067e-10, at_first_optimum: -4.427078475040379e-09, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -1.1226690847948234e-07, at_first_optimum: -4.846954931671475e-07, frozen: true}
    "R.pose0": {at_start: -0.000559684615515166, at_first_optimum: 7.158076456262002e-05, frozen: false}
    "R.twist0": {at_start: 0.0005787310511346504, at_first_optimum: -0.00013717078415905455, frozen: false}
    "R.pose1": {at_start: -0.14269952588018286, at_first_optimum: -0.001324444300875212, frozen: false}
    "R.pose2": {at_start: -0.0001995551325932371, at_first_optimum: 1.6700932097442984e-05, frozen: false}
objective:
  training_before: 1.454196975956107
  training_after: 0.6982475085492933
validation_mse:
  configured: {x: 1.0191599566599663, y: 0.7275580632695691, z: 0.00019165545070187168, roll: 2.4767380725451123e-05, pitch: 2.4810497726469507e-05, yaw: 0.00044870650716812976}
  tuned: {x: 0.6283140403200965, y: 0.5370096060496452, z: 7.996552382264196e-05, roll: 2.080907992829169e-05, pitch: 1.681049320775402e-05, yaw: 0.0004412203015379245}
  tuned_ci95: {x: 0.405918040359707, y: 0.11230231448020495, z: 1.1092616003851958e-05, roll: 8.157123388650454e-08, pitch: 8.052516222004182e-08, yaw: 0.0002349719084283534}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.08711310604350783, 0.24947483653733907, 0.17723142163906141, 1.7284589357605622, 0.12569755864311402, 0.79905613693824, 1.3130103008932377, 0.4657769644750306, 1.034281115867343, 0.30304002640352934]
  y: [0.47429116421420886, 0.5758471372495698, 0.4552522119439393, 0.7196043593258341, 0.3723554859144208, 0.7903378673570811, 0.2698615905717683, 0.48904353479108437, 0.6220293460173844, 0.6014733631111627]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 1.6153926261432439, feasible: false}
values:
  "Q.ax": 0.11635889960346407
  "Q.ay": 0.11597239314899446
  "Q.az": 0.11550949897620996
  "Q.pitch": 0.04190075816037345
  "Q.roll": 0.11564002868164827
  "Q.vpitch": 0.1155057844187845
  "Q.vroll": 0.11551003593519828
  "Q.vx": 1.4847395440461187e-05
  "Q.vy": 0.13131097947950174
  "Q.vyaw": 0.11551008125953542
  "Q.vz": 0.036743650214332006
  "Q.x": 0.005593280156901684
  "Q.y": 0.6224925978483355
  "Q.yaw": 0.04263107269819889
  "Q.z": 0.0008369592416036407
  "R.imu0.angular_velocity": 1.3455611793843398
  "R.imu0.linear_acceleration": 1.3408942550315879
  "R.imu0.orientation": 10.169483328856638
  "R.pose0": 164.6855486491288
  "R.pose1": 340.74050464504694
  "R.pose2": 0.004066905119317386
  "R.twist0": 0.06945921722773238
