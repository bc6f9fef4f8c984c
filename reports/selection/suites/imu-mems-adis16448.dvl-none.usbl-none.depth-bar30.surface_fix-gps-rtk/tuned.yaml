# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 86
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 145879.19389215612, converged: false, iterations: 20, evaluations: 86, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 9.64225923308648e-07, at_first_optimum: -1.0505669465704823e-05, frozen: false}
    "Q.y": {at_start: -4.78282862954407e-05, at_first_optimum: -3.905857039590195e-06, frozen: false}
    "Q.z": {at_start: 0.027038793632532303, at_first_optimum: 0.00023227991152410707, frozen: false}
    "Q.roll": {at_start: -0.009611556350540092, at_first_optimum: -0.0001811982658387363, frozen: false}
    "Q.pitch": {at_start: -0.0030191950953600217, at_first_optimum: -0.00015655952778700026, frozen: false}
    "Q.yaw": {at_start: -2.297898519358359e-06, at_first_optimum: -2.1651669368241075e-06, frozen: false}
    "Q.vx": {at_start: -0.06854013552022895, at_first_optimum: 0.0018441261457205027, frozen: false}
    "Q.vy": {at_start: -0.1687858283079741, at_first_optimum: -0.001812972045831119, frozen: false}
    "Q.vz": {at_start: 0.2670168129053449, at_first_optimum: -0.00605190418086095, frozen: false}
    "Q.vroll": {at_start: -1.282319307789744e-09, at_first_optimum: -6.484628155684572e-09, frozen: true}
    "Q.vpitch": {at_start: 6.176181094774326e-11, at_first_optimum: -3.5100242149366707e-09, frozen: true}
    "Q.vyaw": {at_start: 3.7991768908132794e-12, at_first_optimum: 1.8640028863150494e-09, frozen: true}
    "Q.ax": {at_start: -9.423457959812702e-11, at_first_optimum: 7.115810332246433e-07, frozen: true}
    "Q.ay": {at_start: -1.4981559278347318e-08, at_first_optimum: 2.6664707246874108e-06, frozen: false}
    "Q.az": {at_start: -1.7916341755632717e-07, at_first_optimum: 9.487101904776264e-05, frozen: false}
    "R.imu0.orientation": {at_start: 0.02269599075410271, at_first_optimum: 0.0010819494008009892, frozen: false}
    "R.imu0.angular_velocity": {at_start: 1.1211793522141564e-09, at_first_optimum: 7.910766838697296e-09, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 8.96295319875597e-07, at_first_optimum: -0.00010120853871309941, frozen: false}
    "R.pose0": {at_start: -0.0666285284388653, at_first_optimum: 0.005199275956331631, frozen: false}
    "R.pose2": {at_start: -0.00011789321112598984, at_first_optimum: -0.00013546096412232113, frozen: false}
objective:
  training_before: 836223.8085074937
  training_after: 145879.19389215612
validation_mse:
  configured: {x: 632699.0374163481, y: 526262.1766327636, z: 0.0005492798275699699, roll: 9.672124009634549e-05, pitch: 9.688346954617739e-05, yaw: 0.007814200241340765}
  tuned: {x: 158852.94603450294, y: 178957.29713075407, z: 0.006050948160425804, roll: 9.687677677831298e-05, pitch: 9.908668812820968e-05, yaw: 0.007813493876880526}
  tuned_ci95: {x: 89755.86093242823, y: 106149.67783174185, z: 0.004691215982590163, roll: 3.794923924508449e-07, pitch: 4.585741134124071e-07, yaw: 0.004203830600189179}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [69036.98372179853, 143001.5628695667, 482175.6587898082, 106267.1972319631, 249139.37894074165, 91388.53164488837, 108087.58354758122, 65436.689560245795, 113533.84517380058, 160462.02886463547]
  y: [119392.86599377843, 222619.86575907082, 132883.31635306464, 134608.85583785916, 80186.56126712468, 39500.83351064288, 554660.6701228824, 64678.54316777274, 190919.46927150068, 250121.99002384435]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 470010.63806057227, feasible: false}
values:
  "Q.ax": 0.0045335636750436946
  "Q.ay": 0.004530197292727867
  "Q.az": 0.004391286102409973
  "Q.pitch": 0.01928637142946282
  "Q.roll": 0.006033933057257153
  "Q.vpitch": 0.00453486240845393
  "Q.vroll": 0.004534884073764025
  "Q.vx": 0.9620149422068458
  "Q.vy": 1.6125162902540682
  "Q.vyaw": 0.004534838009454403
  "Q.vz": 0.0018523428319130386
  "Q.x": 0.001007186805252295
  "Q.y": 0.00100579198874341
  "Q.yaw": 0.0045397752159144844
  "Q.z": 8.871540840649382e-07
  "R.imu0.angular_velocity": 2.666813157216988
  "R.imu0.linear_acceleration": 2.764244061417357
  "R.imu0.orientation": 0.019082363898326536
  "R.pose0": 2.664376166054244
  "R.pose2": 2.9566667333672316
