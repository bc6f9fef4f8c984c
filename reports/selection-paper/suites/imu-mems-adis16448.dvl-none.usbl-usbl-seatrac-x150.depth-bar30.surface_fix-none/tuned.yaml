# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
filter: "filter.yaml"
period: none
seeds:
  training: {first: 101, count: 4}
  validation: {first: 1001, count: 20}
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  converged: false
  iterations: 60
  evaluations: 218
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 1.3835221987286523, converged: false, iterations: 60, evaluations: 218, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 8.446785310816447e-06, at_first_optimum: -4.621724823638707e-09, frozen: false}
    "Q.y": {at_start: 2.644442573341015e-05, at_first_optimum: 2.0069520129108247e-06, frozen: false}
    "Q.z": {at_start: -3.241422738831257e-05, at_first_optimum: 8.589429487116556e-07, frozen: false}
    "Q.roll": {at_start: -1.105318686871863e-05, at_first_optimum: -3.306333997084497e-10, frozen: false}
    "Q.pitch": {at_start: -8.198844209060925e-06, at_first_optimum: -7.261667368979263e-05, frozen: false}
    "Q.yaw": {at_start: -9.727420681051718e-07, at_first_optimum: -2.779276558356088e-07, frozen: true}
    "Q.vx": {at_start: 0.034600666447743095, at_first_optimum: 0.0004897940803787706, frozen: false}
    "Q.vy": {at_start: 0.05787145459939884, at_first_optimum: 0.0001259687077064776, frozen: false}
    "Q.vz": {at_start: 0.0007786609837130419, at_first_optimum: 0.00033249056808153197, frozen: false}
    "Q.vroll": {at_start: 1.863971099994436e-12, at_first_optimum: -1.856894198519671e-15, frozen: true}
    "Q.vpitch": {at_start: -2.7796943257786066e-13, at_first_optimum: 5.458719968969689e-08, frozen: true}
    "Q.vyaw": {at_start: -5.0810056431282376e-14, at_first_optimum: -2.09540754659101e-09, frozen: true}
    "Q.ax": {at_start: 2.0931666263283385e-08, at_first_optimum: 0.049390407828111244, frozen: false}
    "Q.ay": {at_start: 5.283502663719572e-08, at_first_optimum: 0.05030781854478046, frozen: false}
    "Q.az": {at_start: -1.9887500097002964e-10, at_first_optimum: 7.594133513903559e-05, frozen: false}
    "R.imu0.orientation": {at_start: 2.2775723074493284e-05, at_first_optimum: 7.293555825650188e-05, frozen: false}
    "R.imu0.angular_velocity": {at_start: -1.3322559978529757e-12, at_first_optimum: -6.252485980602516e-08, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -1.3019313653222504e-08, at_first_optimum: -0.10155625226791835, frozen: false}
    "R.pose0": {at_start: -0.00210061508146355, at_first_optimum: 0.00016864669868264592, frozen: false}
    "R.pose1": {at_start: -0.09115525654556536, at_first_optimum: 0.00040029358019394966, frozen: false}
objective:
  training_before: 4.439538396570292
  training_after: 1.3835221987286523
validation_mse:
  configured: {x: 2.2254238915276785, y: 3.0599964493895477, z: 0.0005305035535423175, roll: 9.645859633089477e-05, pitch: 9.694982579095273e-05, yaw: 0.006618127556550402}
  tuned: {x: 1.0510482889391768, y: 0.5943588129417289, z: 0.0002452108488289409, roll: 9.961347307547086e-05, pitch: 8.880480111992186e-05, yaw: 0.0066203482775029476}
  tuned_ci95: {x: 0.3721596194288221, y: 0.22279087731030087, z: 6.539790386932261e-06, roll: 8.893930966443264e-07, pitch: 1.0549459940008191e-06, yaw: 0.002012796225343417}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.47537295636253507, 0.7731904268978996, 1.0271302292426527, 1.00462292533965, 0.7270868935705205, 0.7033541350587296, 1.6335792880290905, 0.49002786363442846, 0.5326351083232487, 1.0599733185255606, 1.0678903557146346, 0.5339695009188866, 0.6664151764624006, 1.411498008176093, 0.7114898030825438, 2.6430106682400516, 0.8570487386921961, 0.5483676969599117, 3.6364548654933047, 0.5178478200591989]
  y: [0.15453948664585912, 0.4531086495456069, 0.520964829526923, 0.33898883120204965, 0.5597599984884695, 0.3702541962963853, 0.3590999914246374, 0.6457238437468515, 0.5488673510940022, 0.5183629545528845, 0.5466050072086158, 0.42174398677645747, 0.4820919750600514, 0.8407407407658244, 0.4020954852569037, 0.868115002114118, 0.36680994255734684, 0.9423530117719415, 2.411844409538486, 0.13510656526115955]
values:
  "Q.ax": 9.999999999999982e-09
  "Q.ay": 9.999999999999982e-09
  "Q.az": 6.87877052367362e-05
  "Q.pitch": 7.383626534700198e-05
  "Q.roll": 6.509205708982048
  "Q.vpitch": 8.142507690709026e-05
  "Q.vroll": 8.143410158945342e-05
  "Q.vx": 0.00023005712565351595
  "Q.vy": 9.999999999999982e-09
  "Q.vyaw": 8.143457297451978e-05
  "Q.vz": 3.6490177014956246e-05
  "Q.x": 1.0035939747712539e-08
  "Q.y": 1.4405814412408485e-07
  "Q.yaw": 0.0011052448972982127
  "Q.z": 1.020309872210074e-08
  "R.imu0.angular_velocity": 12.850089561087698
  "R.imu0.linear_acceleration": 10000.00000000001
  "R.imu0.orientation": 0.0010000024952153297
  "R.pose0": 0.04721880600134468
  "R.pose1": 0.21148468215393126
