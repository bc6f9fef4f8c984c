# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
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
  evaluations: 71
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 583.1013121898621, converged: false, iterations: 20, evaluations: 71, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.015158276764545158, at_first_optimum: 0.00025216070792189474, frozen: false}
    "Q.roll": {at_start: 0.0020593584373515836, at_first_optimum: 1.1261616661116172e-05, frozen: false}
    "Q.pitch": {at_start: 0.00013518429888131848, at_first_optimum: -0.00013552049712883308, frozen: false}
    "Q.yaw": {at_start: -4.306909165529075e-06, at_first_optimum: -1.977266712818321e-06, frozen: false}
    "Q.vx": {at_start: -0.0029146357992124354, at_first_optimum: 0.0009461045806359198, frozen: false}
    "Q.vy": {at_start: 0.22415483686436594, at_first_optimum: 0.0010831977233657065, frozen: false}
    "Q.vz": {at_start: -0.019693992674716002, at_first_optimum: -0.0015504992701573374, frozen: false}
    "Q.vroll": {at_start: -4.724775455962969e-09, at_first_optimum: -1.1220749323034303e-08, frozen: true}
    "Q.vpitch": {at_start: 1.0993358323281438e-09, at_first_optimum: -3.759411584912342e-09, frozen: true}
    "Q.vyaw": {at_start: 4.722791323400322e-09, at_first_optimum: 2.6445753328763948e-08, frozen: true}
    "Q.ax": {at_start: 8.73092372970417e-07, at_first_optimum: 4.1438365962562396e-07, frozen: true}
    "Q.ay": {at_start: -9.923993668690381e-06, at_first_optimum: -1.032128330928895e-05, frozen: false}
    "Q.az": {at_start: 1.436961196235094e-07, at_first_optimum: 1.0389289483764489e-07, frozen: true}
    "R.imu0.orientation": {at_start: -0.0025001248103010947, at_first_optimum: 0.00012371102059568925, frozen: false}
    "R.imu0.angular_velocity": {at_start: -1.079789929436608e-09, at_first_optimum: -1.1469171214556255e-08, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 8.968475460700758e-06, at_first_optimum: -5.765080314452497e-05, frozen: false}
    "R.pose0": {at_start: -0.1860959964695332, at_first_optimum: 0.0003425219425364052, frozen: false}
    "R.twist0": {at_start: 1.789054333028163e-05, at_first_optimum: -0.0010034792688594146, frozen: false}
objective:
  training_before: 803.1393247556881
  training_after: 583.1013121898621
validation_mse:
  configured: {x: 57.61491721545188, y: 3323.013952202406, z: 0.00019450351219280087, roll: 9.671383096703377e-05, pitch: 9.685678863327955e-05, yaw: 0.00774412446836985}
  tuned: {x: 1757.5903611086724, y: 3430.8080570490442, z: 0.0014577495891753415, roll: 9.818411046062727e-05, pitch: 9.965507148861392e-05, yaw: 0.007745682753798344}
  tuned_ci95: {x: 3397.8000474078262, y: 2722.491920455145, z: 9.142383647248466e-06, roll: 4.050922164639478e-07, pitch: 5.033926642622977e-07, yaw: 0.004132453362886722}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [68.11490895267336, 299.57038040472, 1306.2694169567822, 126.3812727047842, 15230.595223858181, 53.12754686012341, 373.2894436045795, 68.58000799443911, 28.46981325210191, 21.50559649834001]
  y: [400.65159935236096, 51.45764918739211, 2149.941041836433, 5696.5917705804, 2754.0198171066577, 11734.573708248716, 109.79253987337671, 50.1554287977338, 6383.610270803369, 4977.286744704005]
values:
  "Q.ax": 0.20958236196583244
  "Q.ay": 0.2335886866376858
  "Q.az": 0.2111956809720889
  "Q.pitch": 0.8852859556200311
  "Q.roll": 0.19305351779275096
  "Q.vpitch": 0.21125629252499262
  "Q.vroll": 0.21126983567251872
  "Q.vx": 21.529393487544375
  "Q.vy": 0.00015582224907162749
  "Q.vyaw": 0.21122933021116644
  "Q.vz": 67.47720163313643
  "Q.x": 0.0009999999966056993
  "Q.y": 0.0009999999966056993
  "Q.yaw": 0.2242160252652217
  "Q.z": 0.0009266168636392328
  "R.imu0.angular_velocity": 1.1153799684642753
  "R.imu0.linear_acceleration": 1.156035589420517
  "R.imu0.orientation": 0.3378267409484314
  "R.pose0": 0.026373388388549593
  "R.twist0": 1.3333847033153887
