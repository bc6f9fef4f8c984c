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
  converged: false
  iterations: 20
  evaluations: 91
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 10.098097411772644, converged: false, iterations: 20, evaluations: 91, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -3.6275080815973878e-06, at_first_optimum: -1.2031188273457443e-05, frozen: false}
    "Q.y": {at_start: 8.967586590239924e-06, at_first_optimum: 5.859450293758932e-06, frozen: false}
    "Q.z": {at_start: -5.75272555760484e-05, at_first_optimum: 1.6644512362786064e-05, frozen: false}
    "Q.roll": {at_start: 9.563970743656144e-06, at_first_optimum: 5.1687482106903085e-06, frozen: false}
    "Q.pitch": {at_start: -4.526074667129938e-06, at_first_optimum: -2.712267777956881e-06, frozen: false}
    "Q.yaw": {at_start: -7.207621494745231e-07, at_first_optimum: -8.55813356448637e-07, frozen: true}
    "Q.vx": {at_start: 0.02627977131509028, at_first_optimum: 0.00022472341187904874, frozen: false}
    "Q.vy": {at_start: -0.00548529927433481, at_first_optimum: -0.00023906425687212759, frozen: false}
    "Q.vz": {at_start: 5.0860554154821515e-05, at_first_optimum: -1.4705127192992119e-06, frozen: false}
    "Q.vroll": {at_start: 1.4795220422487957e-12, at_first_optimum: 9.381796017506386e-13, frozen: true}
    "Q.vpitch": {at_start: -1.1450715547831597e-12, at_first_optimum: -4.979927767829222e-13, frozen: true}
    "Q.vyaw": {at_start: 3.1154961224296835e-14, at_first_optimum: 1.4138267373428159e-14, frozen: true}
    "Q.ax": {at_start: 8.683769601404428e-10, at_first_optimum: 1.0064393863651083e-09, frozen: true}
    "Q.ay": {at_start: 4.379812632219821e-10, at_first_optimum: 4.623823545716447e-10, frozen: true}
    "Q.az": {at_start: -7.595110327957566e-11, at_first_optimum: -8.284751412775783e-11, frozen: true}
    "R.imu0.orientation": {at_start: -4.1869569381823875e-06, at_first_optimum: -5.398826907326673e-07, frozen: false}
    "R.imu0.angular_velocity": {at_start: -3.3016011121771515e-13, at_first_optimum: -4.323638423365935e-13, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 1.2245461787438536e-08, at_first_optimum: -1.129050287379081e-09, frozen: true}
    "R.pose0": {at_start: -0.0010476837194941296, at_first_optimum: -4.766752659000845e-06, frozen: false}
    "R.pose1": {at_start: -0.01974289373864977, at_first_optimum: 1.643055979924189e-05, frozen: false}
    "R.pose2": {at_start: -2.711609615140351e-06, at_first_optimum: -7.386262141576112e-06, frozen: false}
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
