# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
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
  evaluations: 68
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 0.6509159458623787, converged: false, iterations: 20, evaluations: 68, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0.007830489856078102, at_first_optimum: 0.004009258755932656, frozen: false}
    "Q.y": {at_start: -0.13802048446124449, at_first_optimum: -0.001829568837976872, frozen: false}
    "Q.z": {at_start: 5.8186718816139385e-05, at_first_optimum: 7.176931833973396e-07, frozen: false}
    "Q.roll": {at_start: -1.2662350045020398e-06, at_first_optimum: -1.0655327380319863e-05, frozen: false}
    "Q.pitch": {at_start: 6.9546369376812745e-06, at_first_optimum: -3.222836041700268e-05, frozen: false}
    "Q.yaw": {at_start: 1.1973002561166323e-05, at_first_optimum: 0.00012174846751116466, frozen: false}
    "Q.vx": {at_start: 0.05014367386439592, at_first_optimum: -0.003958128430332357, frozen: false}
    "Q.vy": {at_start: -0.21859989712112546, at_first_optimum: 0.004574851628265812, frozen: false}
    "Q.vz": {at_start: 1.6620000078857578e-05, at_first_optimum: 6.497400070809002e-05, frozen: false}
    "Q.vroll": {at_start: -1.9520543629975893e-09, at_first_optimum: -6.88993451379922e-10, frozen: true}
    "Q.vpitch": {at_start: -2.978693264918255e-10, at_first_optimum: -7.920217372600787e-10, frozen: true}
    "Q.vyaw": {at_start: 1.6502919081901633e-09, at_first_optimum: -6.153214472709331e-10, frozen: true}
    "Q.ax": {at_start: 6.238044833412863e-07, at_first_optimum: 1.5259743762190854e-06, frozen: false}
    "Q.ay": {at_start: 3.9345353984198367e-07, at_first_optimum: -9.901567721139459e-09, frozen: true}
    "Q.az": {at_start: 3.121874240261581e-11, at_first_optimum: -4.141818094673331e-10, frozen: true}
    "R.imu0.orientation": {at_start: -9.062741611442189e-05, at_first_optimum: -0.0012219176097593338, frozen: false}
    "R.imu0.angular_velocity": {at_start: 5.997295183103478e-10, at_first_optimum: 2.1084556651239224e-09, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -1.1174944218182665e-06, at_first_optimum: -1.5309675287422382e-06, frozen: false}
    "R.pose0": {at_start: 9.881015193823251e-05, at_first_optimum: 0.0013129931785246184, frozen: false}
    "R.twist0": {at_start: -0.002594055450450257, at_first_optimum: 9.075869715006947e-08, frozen: false}
    "R.pose1": {at_start: 0.3011397227363088, at_first_optimum: -0.003032087810427197, frozen: false}
objective:
  training_before: 1.0117325673861859
  training_after: 0.6509159458623787
validation_mse:
  configured: {x: 0.32923901559658625, y: 0.8152477265762595, z: 0.0001944865061469528, roll: 9.67138313125593e-05, pitch: 9.685678173098039e-05, yaw: 0.007744124396356682}
  tuned: {x: 0.3169255194154281, y: 0.4418362453595129, z: 0.0003959995281661307, roll: 3.115262546217092e-05, pitch: 1.0199061963794137e-05, yaw: 0.00770368818198548}
  tuned_ci95: {x: 0.12435186508816262, y: 0.07784482289077929, z: 4.97946600280922e-06, roll: 1.2555870265627056e-07, pitch: 7.578447949916575e-07, yaw: 0.004182545430440156}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.1305215140393172, 0.30327599177337033, 0.22975765316765276, 0.5810890680789516, 0.23647603812863788, 0.24418226518607658, 0.6794131083217839, 0.25525779824965333, 0.20503666933699233, 0.3042450878718454]
  y: [0.2678135978351953, 0.49240794704806423, 0.3675681543107846, 0.5331218183001338, 0.40778450783495923, 0.5192496855332418, 0.4135030520848839, 0.291318800904045, 0.5604565078968201, 0.5651383818470006]
values:
  "Q.ax": 0.26369811919161806
  "Q.ay": 0.28933766871883704
  "Q.az": 0.2884979178798669
  "Q.pitch": 0.026899444371464267
  "Q.roll": 0.3506083987885883
  "Q.vpitch": 0.2884786513305089
  "Q.vroll": 0.2884772141008376
  "Q.vx": 0.09776565136936764
  "Q.vy": 0.844147038645725
  "Q.vyaw": 0.2884760045655535
  "Q.vz": 4.778723939857345
  "Q.x": 0.004550468595391013
  "Q.y": 0.06856856500165358
  "Q.yaw": 0.02317463918289936
  "Q.z": 1.2600501111938594e-05
  "R.imu0.angular_velocity": 1.0120951167300978
  "R.imu0.linear_acceleration": 1.10436450313589
  "R.imu0.orientation": 162.64441234075073
  "R.pose0": 2.6287780168790342
  "R.pose1": 3.9454053296387124
  "R.twist0": 0.0010000133904264745
