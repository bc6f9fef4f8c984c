# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 100
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 3.8960120760281507, converged: false, iterations: 20, evaluations: 100, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 1.155070673543425e-05, at_first_optimum: 1.5807578597960222e-06, frozen: false}
    "Q.y": {at_start: 3.161561222927917e-05, at_first_optimum: 4.6346925067688757e-07, frozen: false}
    "Q.z": {at_start: 3.71357551894062e-05, at_first_optimum: 4.23916446304514e-06, frozen: false}
    "Q.roll": {at_start: 1.26058782729017e-06, at_first_optimum: 2.346317517917185e-06, frozen: false}
    "Q.pitch": {at_start: -4.975017306883651e-06, at_first_optimum: -7.910094449708766e-07, frozen: false}
    "Q.yaw": {at_start: -1.098361171864882e-06, at_first_optimum: -3.4954542050781045e-07, frozen: false}
    "Q.vx": {at_start: 0.07332184777705074, at_first_optimum: -0.0014884421182745592, frozen: false}
    "Q.vy": {at_start: 0.08436944833450329, at_first_optimum: -0.001981676156399494, frozen: false}
    "Q.vz": {at_start: 0.00023485393353781854, at_first_optimum: 0.00011222587143850751, frozen: false}
    "Q.vroll": {at_start: 7.729342432052323e-13, at_first_optimum: 9.50143090508944e-13, frozen: true}
    "Q.vpitch": {at_start: -4.642273741206493e-13, at_first_optimum: -4.8733363968802076e-14, frozen: true}
    "Q.vyaw": {at_start: -6.701233587101918e-15, at_first_optimum: -7.159577054549301e-15, frozen: true}
    "Q.ax": {at_start: 3.7458204234655093e-10, at_first_optimum: 4.990175667934357e-10, frozen: true}
    "Q.ay": {at_start: 5.377888089155488e-10, at_first_optimum: 1.1808015883953525e-09, frozen: true}
    "Q.az": {at_start: 2.0798010791606198e-11, at_first_optimum: 4.258202170796318e-11, frozen: true}
    "R.imu0.orientation": {at_start: 6.030962661035698e-06, at_first_optimum: -8.119637292610434e-07, frozen: false}
    "R.imu0.angular_velocity": {at_start: -3.4599549919908734e-13, at_first_optimum: -8.618124414913107e-13, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 1.0074460003388607e-07, at_first_optimum: -3.1641045510942202e-09, frozen: true}
    "R.pose0": {at_start: -1.2055762417099079e-06, at_first_optimum: 0.00018281577870522537, frozen: false}
    "R.pose1": {at_start: -0.15800089137841428, at_first_optimum: 0.0031986615196350067, frozen: false}
    "R.pose2": {at_start: -5.675007989725695e-06, at_first_optimum: -3.0260650110518385e-05, frozen: false}
objective:
  training_before: 4.438938045753126
  training_after: 3.8960120760281507
validation_mse:
  configured: {x: 2.291080844942951, y: 2.478936829154342, z: 0.0005327529572410757, roll: 9.672132312642207e-05, pitch: 9.688350150797058e-05, yaw: 0.007814200243532224}
  tuned: {x: 2.4230949665265578, y: 2.1964424584915974, z: 0.0005015475167172346, roll: 9.694727886430164e-05, pitch: 9.960433681113702e-05, yaw: 0.007816057847904408}
  tuned_ci95: {x: 0.8579591420967135, y: 0.2989414810015296, z: 0.00011460572662393296, roll: 3.797670856400564e-07, pitch: 4.6061467476212404e-07, yaw: 0.004203532477491058}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [1.6057548054929647, 2.39453747831548, 2.760957488791737, 2.223101717872201, 1.8340553868416392, 1.6898156871310024, 5.678708600849379, 1.7107092122913328, 2.159804932832327, 2.1735043548475144]
  y: [2.4280253036982473, 1.9044827038811096, 2.0461299479214703, 1.9225541071480823, 1.9919512865412328, 2.119181564030549, 2.3427056386304015, 1.9346914213712232, 2.001457665169665, 3.273244946523994]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 5.555543672640718, feasible: false}
values:
  "Q.ax": 0.31298306521699626
  "Q.ay": 0.3129685160767719
  "Q.az": 0.313022496843844
  "Q.pitch": 0.9466812702063785
  "Q.roll": 0.14149544088301824
  "Q.vpitch": 0.3130259324321572
  "Q.vroll": 0.31302580155090237
  "Q.vx": 0.40798750963657276
  "Q.vy": 0.9620541599215614
  "Q.vyaw": 0.3130259037028112
  "Q.vz": 0.09580235072941713
  "Q.x": 0.0002476749711570949
  "Q.y": 3.28293264426319e-05
  "Q.yaw": 0.38095377604792513
  "Q.z": 0.00011786538392314513
  "R.imu0.angular_velocity": 0.9872744369945085
  "R.imu0.linear_acceleration": 0.9876180702733818
  "R.imu0.orientation": 0.43655606250581874
  "R.pose0": 3.942779910001722
  "R.pose1": 5.354645953546473
  "R.pose2": 50.30166014691639
