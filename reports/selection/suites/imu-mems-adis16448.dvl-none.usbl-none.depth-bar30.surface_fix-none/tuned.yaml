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
  largest_elasticity:  # |d log J / d log theta| of a parameter free to move, at the tuned point
    {parameter: "R.pose0", value: 0.00970594450611556}
  iterations: 20
  evaluations: 77
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 385084.7717327447, converged: false, iterations: 20, evaluations: 77, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # flat: both below the threshold (the training data barely constrain it)
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.z": {at_start: -0.008082429128198905, at_first_optimum: 0.0005996096910831679, flat: false}
    "Q.roll": {at_start: -0.004726672337175866, at_first_optimum: -0.0022349800703556112, flat: false}
    "Q.pitch": {at_start: -0.006442530985356812, at_first_optimum: -1.513233013645316e-06, flat: false}
    "Q.yaw": {at_start: -4.362188186136719e-06, at_first_optimum: -1.5539941251771578e-06, flat: false}
    "Q.vx": {at_start: 0.11479578589454784, at_first_optimum: -0.005180772832534855, flat: false}
    "Q.vy": {at_start: -0.03240377006146619, at_first_optimum: -0.0017366420896665423, flat: false}
    "Q.vz": {at_start: 0.12958745354732626, at_first_optimum: -0.0049800863339017, flat: false}
    "Q.vroll": {at_start: -2.330620780790439e-10, at_first_optimum: 7.186853454566543e-07, flat: true}
    "Q.vpitch": {at_start: 5.102215192438478e-10, at_first_optimum: -2.7117938950011264e-10, flat: true}
    "Q.vyaw": {at_start: 2.147267931354529e-11, at_first_optimum: 3.6546855280453886e-08, flat: true}
    "Q.ax": {at_start: -2.0887092855508337e-07, at_first_optimum: 4.87194059484849e-07, flat: true}
    "Q.ay": {at_start: -4.3821413358485944e-08, at_first_optimum: 8.583337211758622e-06, flat: false}
    "Q.az": {at_start: 2.4659619185891253e-07, at_first_optimum: 3.2192266836606374e-06, flat: false}
    "R.imu0.orientation": {at_start: 0.007501720223165262, at_first_optimum: 0.003831136845737968, flat: false}
    "R.imu0.angular_velocity": {at_start: -3.762714804811156e-10, at_first_optimum: -1.199939702561647e-06, flat: false}
    "R.imu0.linear_acceleration": {at_start: 4.729873089709228e-07, at_first_optimum: -1.2988466706750496e-05, flat: false}
    "R.pose0": {at_start: -0.20022566246100404, at_first_optimum: 0.00970594450611556, flat: false}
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
consistency:  # the tuned filter on the validation seeds, pooled over them (docs/consistency.md)
  verdict: fail
  runs: 10
  lags: 5
  innovations: true
  inputs:
    "imu0.orientation":
      verdict: fail
      nis: {mean: 44.277596616926665, dof_sum: 5066610, updates: 1688870, rejected: 0, band: [2.9963068775112403, 3.003695365770714], verdict: high}
      components:
        "roll": {samples: 1688770, skipped: 100, mean_sigma: 0.12956960521839603, mean_limit: 0.0015082135503357431, mean: high, rho: [-0.19207328666662876, -0.11573799317196495, -0.0723587822138677, -0.04447949994858721, -0.027170910704280102], rho_limit: [0.0015082081918282727, 0.0015082037263908377, 0.0015081992609401818, 0.0015081947954763042, 0.0015081903299992054], ljung_box: 98354.83618349412, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "pitch": {samples: 1688770, skipped: 100, mean_sigma: -0.00014684116459630375, mean_limit: 0.0015082135503357431, mean: pass, rho: [-0.5007493281887491, 0.0019264458313841667, -0.0007692402703003408, 0.00028687127324093217, -0.00017885813929187627], rho_limit: [0.0015082081918282727, 0.0015082037263908377, 0.0015081992609401818, 0.0015081947954763042, 0.0015081903299992054], ljung_box: 423469.35997047665, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "yaw": {samples: 1688770, skipped: 100, mean_sigma: 3.376044806304804e-05, mean_limit: 0.0015082135503357431, mean: pass, rho: [-0.49709198665507714, -0.00014359674780312014, -0.0017024990780779177, 0.0009512770900362106, 9.795065445885507e-05], rho_limit: [0.0015082081918282727, 0.0015082037263908377, 0.0015081992609401818, 0.0015081947954763042, 0.0015081903299992054], ljung_box: 417305.25495749613, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.angular_velocity":
      verdict: fail
      nis: {mean: 0.08383253877753993, dof_sum: 5066640, updates: 1688880, rejected: 0, band: [2.996306888441578, 3.0036953548270935], verdict: low}
      components:
        "vroll": {samples: 1688780, skipped: 100, mean_sigma: -1.519501546289967e-05, mean_limit: 0.0015082090849353267, mean: pass, rho: [-0.4995506097772403, -0.0008158580147321383, 0.00026366196349354547, 0.00032142030196475257, -1.5463430125123392e-05], rho_limit: [0.0015082037264754513, 0.0015081992610776792, 0.001508194795666686, 0.0015081903302424718, 0.0015081858648050362], ljung_box: 421440.83084645355, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vpitch": {samples: 1688780, skipped: 100, mean_sigma: -1.8010402756551805e-07, mean_limit: 0.0015082090849353267, mean: pass, rho: [-0.5003511958425135, 0.0008924757360711368, -0.0009747545814095872, 0.00028353656585515145, 0.0007979371815925761], rho_limit: [0.0015082037264754513, 0.0015081992610776792, 0.001508194795666686, 0.0015081903302424718, 0.0015081858648050362], ljung_box: 422795.46586671344, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vyaw": {samples: 1688780, skipped: 100, mean_sigma: -3.324992714491258e-07, mean_limit: 0.0015082090849353267, mean: pass, rho: [-0.49260281593876515, 0.0035566221956194006, 0.005504971665881045, 0.004745256259727652, 0.003233331986607988], rho_limit: [0.0015082037264754513, 0.0015081992610776792, 0.001508194795666686, 0.0015081903302424718, 0.0015081858648050362], ljung_box: 409926.3279635894, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.linear_acceleration":
      verdict: fail
      nis: {mean: 79.24577474947087, dof_sum: 5066640, updates: 1688880, rejected: 0, band: [2.996306888441578, 3.0036953548270935], verdict: high}
      components:
        "ax": {samples: 1688780, skipped: 100, mean_sigma: -4.297001273010475e-06, mean_limit: 0.0015082090849353267, mean: pass, rho: [-0.47216394818346974, -0.02545981108798974, -0.002546465764787305, 1.8648480746916412e-05, 5.087917427158133e-06], rho_limit: [0.0015082037264754513, 0.0015081992610776792, 0.001508194795666686, 0.0015081903302424718, 0.0015081858648050362], ljung_box: 377602.88826570724, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "ay": {samples: 1688780, skipped: 100, mean_sigma: 1.7583224761786596e-05, mean_limit: 0.0015082090849353267, mean: pass, rho: [-0.47200482528943755, -0.02569078600269138, -0.0021788307538207737, -0.00035694944005708475, 4.138186774414565e-05], rho_limit: [0.0015082037264754513, 0.0015081992610776792, 0.001508194795666686, 0.0015081903302424718, 0.0015081858648050362], ljung_box: 377366.4020880017, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "az": {samples: 1688780, skipped: 100, mean_sigma: -1.3753409808993976e-05, mean_limit: 0.0015082090849353267, mean: pass, rho: [-0.47151918574037066, -0.02762015562945386, 0.0006153155205286613, -0.0012199482512682855, -0.0003493609471121717], rho_limit: [0.0015082037264754513, 0.0015081992610776792, 0.001508194795666686, 0.0015081903302424718, 0.0015081858648050362], ljung_box: 376761.40422929573, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "pose0":
      verdict: fail
      nis: {mean: 1.224079105825105, dof_sum: 337780, updates: 337780, rejected: 0, band: [0.9952364041248867, 1.0047748120813618], verdict: high}
      components:
        "z": {samples: 337680, skipped: 100, mean_sigma: 0.7507458745507929, mean_limit: 0.0033728375282347073, mean: high, rho: [0.868905251060513, 0.8681822837144958, 0.8669933860251456, 0.8663568190542332, 0.8652894138574627], rho_limit: [0.00337277759846362, 0.0033727276561742576, 0.003372677713145355, 0.003372627769376878, 0.003372577824868795], ljung_box: 1269700.4753330946, ljung_box_limit: 11.070497693516351, whiteness: fail}
  nees:
    horizontal: {dof: 2, runs: 10, times: 67555, band: [0.9590777392264874, 3.416960690283832], inside: 0, below: 1, above: 0, verdict: low}
    pose: {dof: 6, runs: 10, times: 67555, band: [4.048174804284185, 8.329767487717312], inside: 0, below: 0, above: 1, verdict: high}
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
