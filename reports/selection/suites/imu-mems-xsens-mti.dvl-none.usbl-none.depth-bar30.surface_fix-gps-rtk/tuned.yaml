# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 63
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 102562.67437107285, converged: false, iterations: 20, evaluations: 63, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -1.4638658580669008e-05, at_first_optimum: 0.0003428958893402923, frozen: false}
    "Q.y": {at_start: -7.191670615635589e-05, at_first_optimum: -0.00019353148615160756, frozen: false}
    "Q.z": {at_start: -0.022747931359879986, at_first_optimum: 0.0037518078051760996, frozen: false}
    "Q.roll": {at_start: -0.0025435875491674805, at_first_optimum: 0.0002028317851339989, frozen: false}
    "Q.pitch": {at_start: -0.0004525009703825191, at_first_optimum: 0.0052670477083554355, frozen: false}
    "Q.yaw": {at_start: -3.7012692308584573e-07, at_first_optimum: -2.29687031160695e-05, frozen: false}
    "Q.vx": {at_start: 0.13828382616632146, at_first_optimum: -0.004089616230511089, frozen: false}
    "Q.vy": {at_start: 0.39515164472744324, at_first_optimum: -0.0006362315588358059, frozen: false}
    "Q.vz": {at_start: 0.19373811446910844, at_first_optimum: 0.0006293623752096154, frozen: false}
    "Q.vroll": {at_start: -4.571545308642915e-11, at_first_optimum: -4.974589467510635e-07, frozen: true}
    "Q.vpitch": {at_start: -2.262108615614468e-13, at_first_optimum: 2.5867455494309445e-08, frozen: true}
    "Q.vyaw": {at_start: 3.0869885556498954e-14, at_first_optimum: 2.1204322216016228e-08, frozen: true}
    "Q.ax": {at_start: -4.254484186148058e-10, at_first_optimum: 6.836445071226075e-06, frozen: false}
    "Q.ay": {at_start: -1.3085285261634527e-09, at_first_optimum: 1.001040140332882e-06, frozen: false}
    "Q.az": {at_start: -4.2746798315026996e-09, at_first_optimum: -1.0359525022724913e-06, frozen: false}
    "R.imu0.orientation": {at_start: 0.0029470888328861715, at_first_optimum: -0.004355957028626393, frozen: false}
    "R.imu0.angular_velocity": {at_start: 4.333780868214113e-11, at_first_optimum: 4.6054554654057396e-07, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 8.911044135852146e-08, at_first_optimum: -6.520484686944308e-06, frozen: false}
    "R.pose0": {at_start: -0.7040877586159279, at_first_optimum: 0.002669064136980391, frozen: false}
    "R.pose2": {at_start: -0.00020205346477505712, at_first_optimum: -0.00356500011005503, frozen: false}
objective:
  training_before: 1672551.5366368059
  training_after: 102562.67437107285
validation_mse:
  configured: {x: 1145899.3152459916, y: 1294090.1498582177, z: 0.0005032035060378611, roll: 2.4767379336493307e-05, pitch: 2.481049793419182e-05, yaw: 0.0004487065072682848}
  tuned: {x: 94655.25506045588, y: 262091.20109669655, z: 0.00024048938913513452, roll: 7.797503633298255e-06, pitch: 2.8009240787081687e-06, yaw: 0.0004308293035522162}
  tuned_ci95: {x: 68483.76164674682, y: 111392.27464881232, z: 8.299250782835102e-05, roll: 4.47780821376423e-08, pitch: 2.5322963707323844e-07, yaw: 0.0002384403467398031}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [30585.902768546293, 191585.1827412934, 117888.25952457804, 43990.01338400529, 23700.316846775528, 51177.370144364046, 317203.3180932815, 112994.43375643776, 14717.407227069141, 42710.346118207744]
  y: [268778.29784497514, 427882.45660337765, 109249.34727282112, 343560.4463867789, 126197.79865181282, 125188.62307255503, 522518.93024668394, 46343.975409461964, 348529.6317992218, 302662.503679277]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 514520.8320909736, feasible: false}
values:
  "Q.ax": 0.0009798311086308274
  "Q.ay": 0.000980711688426498
  "Q.az": 0.0009808423523803103
  "Q.pitch": 0.0005271212994704455
  "Q.roll": 0.0064448434511344705
  "Q.vpitch": 0.000980732184270294
  "Q.vroll": 0.00098085830595892
  "Q.vx": 0.007978912532600444
  "Q.vy": 0.07082167946319229
  "Q.vyaw": 0.0009807361139464235
  "Q.vz": 0.00017126276604654953
  "Q.x": 0.0009790739642544883
  "Q.y": 0.0010354286355393207
  "Q.yaw": 0.000983254419909046
  "Q.z": 1.3010511221154856e-05
  "R.imu0.angular_velocity": 3.3255142373473467
  "R.imu0.linear_acceleration": 3.3253543702260835
  "R.imu0.orientation": 12.14039855008543
  "R.pose0": 0.48101936624363306
  "R.pose2": 6.394513113696469
