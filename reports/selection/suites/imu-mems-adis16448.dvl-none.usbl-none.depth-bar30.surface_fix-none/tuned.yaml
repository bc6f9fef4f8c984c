# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none"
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
  evaluations: 76
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 385084.7717327447, converged: false, iterations: 20, evaluations: 76, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.008082429128198905, at_first_optimum: 0.0005996096910831679, frozen: false}
    "Q.roll": {at_start: -0.004726672337175866, at_first_optimum: -0.0022349800703556112, frozen: false}
    "Q.pitch": {at_start: -0.006442530985356812, at_first_optimum: -1.513233013645316e-06, frozen: false}
    "Q.yaw": {at_start: -4.362188186136719e-06, at_first_optimum: -1.5539941251771578e-06, frozen: false}
    "Q.vx": {at_start: 0.11479578589454784, at_first_optimum: -0.005180772832534855, frozen: false}
    "Q.vy": {at_start: -0.03240377006146619, at_first_optimum: -0.0017366420896665423, frozen: false}
    "Q.vz": {at_start: 0.12958745354732626, at_first_optimum: -0.0049800863339017, frozen: false}
    "Q.vroll": {at_start: -2.330620780790439e-10, at_first_optimum: 7.186853454566543e-07, frozen: true}
    "Q.vpitch": {at_start: 5.102215192438478e-10, at_first_optimum: -2.7117938950011264e-10, frozen: true}
    "Q.vyaw": {at_start: 2.147267931354529e-11, at_first_optimum: 3.6546855280453886e-08, frozen: true}
    "Q.ax": {at_start: -2.0887092855508337e-07, at_first_optimum: 4.87194059484849e-07, frozen: true}
    "Q.ay": {at_start: -4.3821413358485944e-08, at_first_optimum: 8.583337211758622e-06, frozen: false}
    "Q.az": {at_start: 2.4659619185891253e-07, at_first_optimum: 3.2192266836606374e-06, frozen: false}
    "R.imu0.orientation": {at_start: 0.007501720223165262, at_first_optimum: 0.003831136845737968, frozen: false}
    "R.imu0.angular_velocity": {at_start: -3.762714804811156e-10, at_first_optimum: -1.199939702561647e-06, frozen: false}
    "R.imu0.linear_acceleration": {at_start: 4.729873089709228e-07, at_first_optimum: -1.2988466706750496e-05, frozen: false}
    "R.pose0": {at_start: -0.20022566246100404, at_first_optimum: 0.00970594450611556, frozen: false}
objective:
  training_before: 1264368.2117473888
  training_after: 385084.7717327447
validation_mse:
  configured: {x: 909352.5433323625, y: 892948.2187281379, z: 0.0005493443283487622, roll: 9.671375291203925e-05, pitch: 9.685674250815339e-05, yaw: 0.007744124468403532}
  tuned: {x: 210017.62059478005, y: 255358.10282478566, z: 0.011179090107630787, roll: 2.3740972389871538e-05, pitch: 0.00010003171096515451, yaw: 0.007746349640536519}
  tuned_ci95: {x: 120043.59317775458, y: 222127.0572182618, z: 0.008892091728785684, roll: 1.073070900268999e-07, pitch: 5.051607920579386e-07, yaw: 0.004132391566482892}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [85041.95573069969, 92483.39282060786, 312998.93019119574, 235088.3365452805, 273392.31193534617, 28868.13305747446, 145001.52504067981, 139496.23793565852, 171289.7480674222, 616515.6346234356]
  y: [120254.08368645373, 72312.4227588841, 71600.92811599035, 211761.58023071892, 98365.35650760662, 34159.37917855806, 1026349.8814759649, 79321.74952674868, 536570.9697347424, 302884.6770321892]
values:
  "Q.ax": 0.022964286325714633
  "Q.ay": 0.022881882622143516
  "Q.az": 0.02291570042054643
  "Q.pitch": 5.605128162460054
  "Q.roll": 2.0794796920587732e-05
  "Q.vpitch": 0.022970297434920423
  "Q.vroll": 0.022966371123773588
  "Q.vx": 2.7161677749728605
  "Q.vy": 5.091545870709907
  "Q.vyaw": 0.02297084602344391
  "Q.vz": 0.0043258184589739295
  "Q.x": 0.0009999999691727027
  "Q.y": 0.0009999999691727027
  "Q.yaw": 0.023078947570825136
  "Q.z": 1.0262872944425674e-05
  "R.imu0.angular_velocity": 1.819560730488217
  "R.imu0.linear_acceleration": 1.8562457142794233
  "R.imu0.orientation": 0.017411280725858517
  "R.pose0": 11.639954399133856
