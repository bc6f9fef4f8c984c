# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 56
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 5.721322469632652, converged: false, iterations: 20, evaluations: 56, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -0.0006520038857033793, at_first_optimum: 0.00017093573993315166, frozen: false}
    "Q.y": {at_start: -0.0024221798840357643, at_first_optimum: 0.0017046158644429053, frozen: false}
    "Q.z": {at_start: -0.035255001622891594, at_first_optimum: 5.572327434202299e-07, frozen: false}
    "Q.roll": {at_start: 0.0010646572337108815, at_first_optimum: 1.1137327092024576e-06, frozen: false}
    "Q.pitch": {at_start: 0.0002872351785451325, at_first_optimum: 8.916542086539317e-06, frozen: false}
    "Q.yaw": {at_start: 2.402957913393702e-06, at_first_optimum: 8.492621787887813e-06, frozen: false}
    "Q.vx": {at_start: 0.06979467729113126, at_first_optimum: 0.0013739001588351292, frozen: false}
    "Q.vy": {at_start: 0.4699815363891733, at_first_optimum: 0.0037560872445661273, frozen: false}
    "Q.vz": {at_start: -0.023719252312352536, at_first_optimum: -2.047663663393554e-05, frozen: false}
    "Q.vroll": {at_start: -3.3817421430020667e-09, at_first_optimum: -7.271391191783542e-09, frozen: true}
    "Q.vpitch": {at_start: 9.371920389046637e-10, at_first_optimum: 1.1863501885000053e-09, frozen: true}
    "Q.vyaw": {at_start: -3.033768452331202e-09, at_first_optimum: -1.2034043505094144e-09, frozen: true}
    "Q.ax": {at_start: 2.7855509539050937e-07, at_first_optimum: 7.151119561978856e-07, frozen: true}
    "Q.ay": {at_start: -2.203080241776452e-06, at_first_optimum: -3.155965352208551e-06, frozen: false}
    "Q.az": {at_start: 1.029621156794028e-08, at_first_optimum: 3.9430232177732206e-10, frozen: true}
    "R.imu0.orientation": {at_start: -0.0013606561403149647, at_first_optimum: -1.8544869932697842e-05, frozen: false}
    "R.imu0.angular_velocity": {at_start: 5.479743721656404e-09, at_first_optimum: 7.2884813548149415e-09, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 1.9371089166244647e-06, at_first_optimum: 2.442350391060576e-06, frozen: false}
    "R.pose0": {at_start: -0.48588345299591956, at_first_optimum: -0.00019549231749040795, frozen: false}
    "R.twist0": {at_start: -5.51079880884725e-05, at_first_optimum: -0.0070694837864546676, frozen: false}
    "R.pose2": {at_start: 0.008217122588232812, at_first_optimum: 0.00027937652803772516, frozen: false}
objective:
  training_before: 10.276254299771203
  training_after: 5.721322469632652
validation_mse:
  configured: {x: 2.837343404705924, y: 47.97118130025406, z: 0.00019165585094440147, roll: 2.476738072459753e-05, pitch: 2.4810497752401265e-05, yaw: 0.0004487065072718981}
  tuned: {x: 1.1395275763814836, y: 46.58314828189929, z: 5.465385825172628e-05, roll: 2.452146192637869e-05, pitch: 2.452839496971378e-05, yaw: 0.0004484523529969583}
  tuned_ci95: {x: 0.8831797756823833, y: 35.71226969426269, z: 2.956702542374045e-06, roll: 9.606096742532318e-08, pitch: 1.1368479951934062e-07, yaw: 0.00023455523486266386}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.08910411771294811, 0.4938013329409181, 0.3306514223431421, 3.622008315915378, 0.1752407981427758, 1.147609140662831, 1.321499114216938, 0.6150813504554671, 3.0787861909207224, 0.5214939805037165]
  y: [5.225871690751455, 4.871179132859483, 22.359600149924603, 77.08277876638871, 43.2298058389279, 149.1812238795946, 0.8914472591405364, 0.7989136259628347, 94.49380055072884, 67.69686192471399]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 83.86568051801065, feasible: false}
values:
  "Q.ax": 0.1911227082994539
  "Q.ay": 0.19819270881340975
  "Q.az": 0.19215577491210775
  "Q.pitch": 0.1735661110834609
  "Q.roll": 0.1877522140865203
  "Q.vpitch": 0.19215412455944905
  "Q.vroll": 0.19216919286751985
  "Q.vx": 0.023474347942545853
  "Q.vy": 0.021109378892487964
  "Q.vyaw": 0.1921600198781963
  "Q.vz": 0.28597813150997015
  "Q.x": 0.0007428735233006186
  "Q.y": 0.00073540037019379
  "Q.yaw": 0.17950767917656138
  "Q.z": 0.0010000582409625308
  "R.imu0.angular_velocity": 1.148681622972592
  "R.imu0.linear_acceleration": 1.1200644474922348
  "R.imu0.orientation": 1.3944792300450983
  "R.pose0": 140.75377162230805
  "R.pose2": 0.010828271645274693
  "R.twist0": 78.44003259367776
