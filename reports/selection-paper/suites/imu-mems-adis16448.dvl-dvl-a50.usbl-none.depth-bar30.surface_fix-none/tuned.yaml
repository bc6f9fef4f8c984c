# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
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
  evaluations: 270
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 4.644159625176507, converged: false, iterations: 60, evaluations: 270, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.01677294785939899, at_first_optimum: -0.013525296230796957, frozen: false}
    "Q.roll": {at_start: -0.0003108813194523227, at_first_optimum: -0.008283723293074316, frozen: false}
    "Q.pitch": {at_start: 0.000963249120712801, at_first_optimum: -0.0006586616498513837, frozen: false}
    "Q.yaw": {at_start: 4.089384661543867e-06, at_first_optimum: -0.0006147986021118249, frozen: false}
    "Q.vx": {at_start: 0.11546576655987065, at_first_optimum: -0.00020072240945363294, frozen: false}
    "Q.vy": {at_start: 0.16247295780696197, at_first_optimum: 0.08060298912609584, frozen: false}
    "Q.vz": {at_start: -0.00918343789863773, at_first_optimum: -0.06305025722619721, frozen: false}
    "Q.vroll": {at_start: 2.7283041248629158e-09, at_first_optimum: 9.420245725595336e-08, frozen: true}
    "Q.vpitch": {at_start: 7.212380146851575e-09, at_first_optimum: -2.0022359839930845e-08, frozen: true}
    "Q.vyaw": {at_start: -1.714681008386149e-08, at_first_optimum: -1.2508017602381075e-08, frozen: true}
    "Q.ax": {at_start: -1.6206872364367495e-06, at_first_optimum: -1.8935495970853902e-05, frozen: false}
    "Q.ay": {at_start: -1.4651709961200158e-05, at_first_optimum: 2.587933765381718e-05, frozen: false}
    "Q.az": {at_start: -2.4307139549262523e-08, at_first_optimum: -3.7663067759400075e-06, frozen: false}
    "R.imu0.orientation": {at_start: -0.0006486196873428919, at_first_optimum: 0.013679759413379271, frozen: false}
    "R.imu0.angular_velocity": {at_start: 7.2120935512042504e-09, at_first_optimum: -3.329395269654245e-07, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 1.643407625056408e-05, at_first_optimum: 1.3967402084983483e-06, frozen: false}
    "R.pose0": {at_start: -0.25203517394854724, at_first_optimum: -0.007947997307737646, frozen: false}
    "R.twist0": {at_start: 4.485763603787692e-05, at_first_optimum: -2.646525459094155e-06, frozen: false}
objective:
  training_before: 13.45978646865843
  training_after: 4.644159625176507
validation_mse:
  configured: {x: 1.3773738662106676, y: 5.742216733180888, z: 0.00019270687325882257, roll: 9.645861066036432e-05, pitch: 9.694981706400129e-05, yaw: 0.006618127555333147}
  tuned: {x: 1.954149757608257, y: 6.348810311954974, z: 0.00034950787608015524, roll: 0.00019242105475543328, pitch: 0.008591660031957804, yaw: 0.006541563706759829}
  tuned_ci95: {x: 1.000341055221821, y: 2.864601979144008, z: 0.00012555475226043756, roll: 6.789881292298585e-05, pitch: 0.005197069695719326, yaw: 0.0020318159197464823}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.6661201001383089, 4.936099994401031, 0.3755620840194387, 1.1626870505060702, 4.268289009687748, 0.5062722042339189, 2.3091772875058334, 0.47723430123294397, 4.74093869812722, 7.9137510158260955, 0.638139102131768, 3.2492065512539856, 0.23853252302808187, 0.4710842447200836, 0.9146228279963261, 3.567966663962747, 0.13655266348692136, 1.4390628563968202, 0.1737234220594255, 0.8979725514503644]
  y: [0.3827187301444455, 2.5312021600365293, 2.5774885478258045, 4.759910204938716, 7.3774468711618155, 13.026177708189042, 0.7237193071160725, 0.048133699973861375, 17.63098914753561, 16.72522102110389, 3.1448343606879163, 0.9704870423947197, 3.0159797989323422, 7.72057823322783, 16.069645928745864, 3.554711752336418, 1.1500245126202604, 14.190214679911646, 10.64230026238698, 0.734422269829723]
values:
  "Q.ax": 0.213323251251177
  "Q.ay": 0.2061332543832009
  "Q.az": 0.1757448340893338
  "Q.pitch": 7.135659534003812e-06
  "Q.roll": 0.0012517588338577443
  "Q.vpitch": 0.180602405568376
  "Q.vroll": 0.18058041346624948
  "Q.vx": 0.0009910190370588125
  "Q.vy": 81.06375559969642
  "Q.vyaw": 0.18069580992908582
  "Q.vz": 0.6782048120670818
  "Q.x": 0.0009999999950927453
  "Q.y": 0.0009999999950927453
  "Q.yaw": 0.2321948620412176
  "Q.z": 0.007236592943824084
  "R.imu0.angular_velocity": 1.1715265232435168
  "R.imu0.linear_acceleration": 0.8559399069972876
  "R.imu0.orientation": 660.6148705269362
  "R.pose0": 14.304564116572202
  "R.twist0": 0.001050218751914563
