# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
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
  evaluations: 89
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 2.06596475331622, converged: false, iterations: 20, evaluations: 89, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0.0014342621867002774, at_first_optimum: -0.0002069949028385977, frozen: false}
    "Q.y": {at_start: -0.12321261886282533, at_first_optimum: 8.601041374218072e-06, frozen: false}
    "Q.z": {at_start: -5.706288921944079e-05, at_first_optimum: 4.877985959899195e-05, frozen: false}
    "Q.roll": {at_start: 3.011525968533285e-06, at_first_optimum: 5.6126249364608665e-06, frozen: false}
    "Q.pitch": {at_start: 1.738869549580225e-05, at_first_optimum: 1.9642300173430914e-05, frozen: false}
    "Q.yaw": {at_start: 2.0932449872637737e-05, at_first_optimum: -8.632157947909546e-06, frozen: false}
    "Q.vx": {at_start: 0.027586467938583912, at_first_optimum: -0.0005091560444614149, frozen: false}
    "Q.vy": {at_start: -0.21962320882035133, at_first_optimum: 0.0018830093106811648, frozen: false}
    "Q.vz": {at_start: -0.0001992277871387199, at_first_optimum: 8.234249299166732e-05, frozen: false}
    "Q.vroll": {at_start: -1.7022078735902836e-09, at_first_optimum: -1.2558637316326059e-09, frozen: true}
    "Q.vpitch": {at_start: -2.1825638814963396e-10, at_first_optimum: -1.0994568591895391e-09, frozen: true}
    "Q.vyaw": {at_start: 2.9693674795118526e-09, at_first_optimum: 1.8508264628587183e-09, frozen: true}
    "Q.ax": {at_start: 1.067769786401402e-06, at_first_optimum: 3.746481022899823e-06, frozen: false}
    "Q.ay": {at_start: 1.0938799161012661e-07, at_first_optimum: 5.721216723955367e-07, frozen: true}
    "Q.az": {at_start: 8.941767933481986e-10, at_first_optimum: 2.7833079045928407e-09, frozen: true}
    "R.imu0.orientation": {at_start: -0.00010826503486993389, at_first_optimum: -9.529955098172986e-05, frozen: false}
    "R.imu0.angular_velocity": {at_start: -1.0486163087202022e-09, at_first_optimum: 5.014002065477802e-10, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -1.294845763043189e-06, at_first_optimum: -4.35108329403421e-06, frozen: false}
    "R.pose0": {at_start: -0.0005628463573822918, at_first_optimum: -3.405916652499118e-05, frozen: false}
    "R.twist0": {at_start: -0.0024321387791872194, at_first_optimum: 1.8934219138776436e-05, frozen: false}
    "R.pose1": {at_start: 0.31713342257905835, at_first_optimum: -0.0012127500891026418, frozen: false}
objective:
  training_before: 3.085781033077802
  training_after: 2.06596475331622
validation_mse:
  configured: {x: 1.192960725772005, y: 2.4643746665977764, z: 0.0001944873417998668, roll: 9.671383136643526e-05, pitch: 9.685678208953957e-05, yaw: 0.00774412444027818}
  tuned: {x: 1.063123138191357, y: 1.6382206334653933, z: 8.966919088468403e-05, roll: 5.3864797766042806e-05, pitch: 2.3055702618365137e-05, yaw: 0.007686909600495509}
  tuned_ci95: {x: 0.36513435733138133, y: 0.2764224255324524, z: 2.0312992244814577e-05, roll: 2.160895437402913e-07, pitch: 1.1996216363075207e-07, yaw: 0.0041481386290475476}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.8291893058671855, 0.8873379032819468, 0.8484548107204044, 1.188778459434469, 0.8609411938623069, 0.8452931414703871, 2.395764434979238, 1.2666843232671374, 0.5297237286681394, 0.9790640803623535]
  y: [1.1885688468318818, 1.887669805601889, 1.5742574849589308, 2.3842230637405084, 1.375468969197621, 1.6449640234178613, 1.327685943809058, 1.1847492518143106, 1.9449388870772446, 1.869680058204628]
values:
  "Q.ax": 0.2267242128328841
  "Q.ay": 0.23722375077256938
  "Q.az": 0.23922034781322538
  "Q.pitch": 0.03870470162533345
  "Q.roll": 0.2857213763647518
  "Q.vpitch": 0.23923537610027382
  "Q.vroll": 0.23923614016615338
  "Q.vx": 0.06916085051131628
  "Q.vy": 10.776818400617442
  "Q.vyaw": 0.23922453184883796
  "Q.vz": 0.2433145347297497
  "Q.x": 0.0004017585114053321
  "Q.y": 1.4418445819920797e-05
  "Q.yaw": 0.044465452053022166
  "Q.z": 0.0006776904083120728
  "R.imu0.angular_velocity": 1.0730585277423
  "R.imu0.linear_acceleration": 1.1427163846513895
  "R.imu0.orientation": 34.789216013659896
  "R.pose0": 23.798591395276567
  "R.pose1": 2.051435059285078
  "R.twist0": 0.41561790235147994
