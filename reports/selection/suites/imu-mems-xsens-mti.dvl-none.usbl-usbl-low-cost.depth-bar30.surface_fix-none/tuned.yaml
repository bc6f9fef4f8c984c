# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
filter: "filter.yaml"
period: none
seeds:
  training: [101, 102]
  validation: {first: 1001, count: 10}
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  converged: false
  iterations: 20
  evaluations: 94
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 5.471283475890042, converged: false, iterations: 20, evaluations: 94, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -4.764685235959221e-06, at_first_optimum: 5.761505530566806e-07, frozen: false}
    "Q.y": {at_start: 7.600289025025643e-06, at_first_optimum: -8.356122018416339e-08, frozen: false}
    "Q.z": {at_start: 7.914676404341945e-06, at_first_optimum: 7.246775453300271e-05, frozen: false}
    "Q.roll": {at_start: 8.467273882262609e-07, at_first_optimum: 0.0004916270007054264, frozen: false}
    "Q.pitch": {at_start: 6.280306579842024e-08, at_first_optimum: -1.4917363310895154e-05, frozen: false}
    "Q.yaw": {at_start: -4.006883972099946e-08, at_first_optimum: -1.919950360385755e-06, frozen: false}
    "Q.vx": {at_start: 0.04119586830587335, at_first_optimum: 0.009183784118043973, frozen: false}
    "Q.vy": {at_start: 0.06686823875090188, at_first_optimum: -0.002041807123596168, frozen: false}
    "Q.vz": {at_start: 5.260662536257098e-05, at_first_optimum: 0.0005474232452639622, frozen: false}
    "Q.vroll": {at_start: 3.004141503755e-17, at_first_optimum: 1.166553376166266e-11, frozen: true}
    "Q.vpitch": {at_start: -1.1678159351194681e-14, at_first_optimum: 6.570307658463149e-13, frozen: true}
    "Q.vyaw": {at_start: 2.3947303772445077e-16, at_first_optimum: 1.991422530294161e-13, frozen: true}
    "Q.ax": {at_start: 4.5111443304778935e-11, at_first_optimum: 1.5502020739646588e-10, frozen: true}
    "Q.ay": {at_start: 8.503002138635689e-11, at_first_optimum: 1.1200356994362058e-09, frozen: true}
    "Q.az": {at_start: -1.9758863930436606e-12, at_first_optimum: -2.9970564044493784e-11, frozen: true}
    "R.imu0.orientation": {at_start: -8.141225683543593e-07, at_first_optimum: -0.0014337405913425953, frozen: false}
    "R.imu0.angular_velocity": {at_start: 4.5329477369434285e-14, at_first_optimum: 7.014339808038341e-11, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 5.828260427403428e-09, at_first_optimum: 1.2109906901122596e-08, frozen: true}
    "R.pose0": {at_start: -0.00012411547290593067, at_first_optimum: 0.002264328672836465, frozen: false}
    "R.pose1": {at_start: -0.10800340982911884, at_first_optimum: -0.009067752554402066, frozen: false}
objective:
  training_before: 9.49604734307354
  training_after: 5.471283475890042
validation_mse:
  configured: {x: 5.151287491943197, y: 5.617932915222523, z: 0.0005022249817398471, roll: 2.4765494211279435e-05, pitch: 2.4803574573281114e-05, yaw: 0.0004406359779023709}
  tuned: {x: 4.698652074398934, y: 3.9510298915548936, z: 0.0005938520638810397, roll: 3.998566351365419e-06, pitch: 1.9521368052482485e-05, yaw: 0.0004345072673029887}
  tuned_ci95: {x: 2.6340232524423643, y: 0.31539954696582806, z: 3.906037478488786e-06, roll: 3.010339147194837e-08, pitch: 9.948238056844846e-08, yaw: 0.00022576009271920689}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [4.829751662545285, 4.018033161418992, 6.660004035590134, 1.737574440552009, 5.16576598436841, 1.966670097788442, 14.119402952418119, 1.9298981460037998, 2.6470291562511212, 3.912391107053023]
  y: [3.768041245715972, 3.9628963290157655, 4.241207397084237, 4.454985355944653, 3.0414169244008593, 3.7477246907346364, 4.155352988258336, 3.8352067767140126, 3.719726110818531, 4.583741096861936]
values:
  "Q.ax": 0.2098274545359338
  "Q.ay": 0.2097759235214823
  "Q.az": 0.20986122355762993
  "Q.pitch": 0.29382748070019377
  "Q.roll": 0.0049010187871556385
  "Q.vpitch": 0.20985792065203734
  "Q.vroll": 0.20985791576531726
  "Q.vx": 0.01973572986061886
  "Q.vy": 0.21331904115440395
  "Q.vyaw": 0.20985792193124725
  "Q.vz": 0.327901340222135
  "Q.x": 0.0002210846443335195
  "Q.y": 0.0010262990682169475
  "Q.yaw": 0.22081285929725783
  "Q.z": 0.0008054623567429235
  "R.imu0.angular_velocity": 1.1175607758661932
  "R.imu0.linear_acceleration": 1.1184832524136377
  "R.imu0.orientation": 37.666559026525626
  "R.pose0": 1.3745869492502636
  "R.pose1": 24.740220975394447
