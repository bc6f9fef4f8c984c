# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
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
  evaluations: 396
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 2.0851009909172284, converged: false, iterations: 60, evaluations: 396, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 3.722993626017395e-06, at_first_optimum: -1.586097513441579e-05, frozen: false}
    "Q.y": {at_start: 2.27507894408106e-05, at_first_optimum: 1.9607748522361227e-12, frozen: false}
    "Q.z": {at_start: 5.3036513666777446e-05, at_first_optimum: 1.1387452293563554e-08, frozen: false}
    "Q.roll": {at_start: -2.9189136498908855e-06, at_first_optimum: -7.039570192674653e-10, frozen: false}
    "Q.pitch": {at_start: -3.1132175601277937e-07, at_first_optimum: -7.701503965245715e-10, frozen: true}
    "Q.yaw": {at_start: -8.148482650036953e-08, at_first_optimum: -1.815723994967007e-10, frozen: true}
    "Q.vx": {at_start: 0.07846218694345897, at_first_optimum: -0.0001979570153457675, frozen: false}
    "Q.vy": {at_start: 0.11376271026295538, at_first_optimum: 0.0001151298559399313, frozen: false}
    "Q.vz": {at_start: 0.00040194767046386834, at_first_optimum: 1.750981051162953e-05, frozen: false}
    "Q.vroll": {at_start: 9.408403189656983e-15, at_first_optimum: 9.674564435309254e-18, frozen: true}
    "Q.vpitch": {at_start: -6.403667848927214e-15, at_first_optimum: 1.9264821635605404e-18, frozen: true}
    "Q.vyaw": {at_start: -4.953683693741523e-16, at_first_optimum: -5.434290029033632e-20, frozen: true}
    "Q.ax": {at_start: 4.2996476065801115e-10, at_first_optimum: 5.387524961421162e-09, frozen: true}
    "Q.ay": {at_start: 6.384437017954904e-10, at_first_optimum: 2.7750001987523814e-08, frozen: true}
    "Q.az": {at_start: -1.2999770544927488e-11, at_first_optimum: -2.696927791000344e-09, frozen: true}
    "R.imu0.orientation": {at_start: 3.79609662204514e-06, at_first_optimum: 1.6630529111026902e-09, frozen: false}
    "R.imu0.angular_velocity": {at_start: 1.7922474427955943e-13, at_first_optimum: 3.0586993884042863e-17, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 9.573643270292094e-09, at_first_optimum: -4.8387608970252257e-08, frozen: true}
    "R.pose0": {at_start: -0.0004429507460994136, at_first_optimum: -4.259241032262687e-05, frozen: false}
    "R.pose1": {at_start: -0.19226389956617504, at_first_optimum: 0.00012375931351071306, frozen: false}
objective:
  training_before: 4.020841975123775
  training_after: 2.0851009909172284
validation_mse:
  configured: {x: 1.9317481814786166, y: 2.7936278288580825, z: 0.0005043157543343372, roll: 2.4698650339795762e-05, pitch: 2.48273900428834e-05, yaw: 0.0004009090187127168}
  tuned: {x: 1.459416301060944, y: 1.3765746508621983, z: 0.00022130630837253898, roll: 2.4903066603948575e-05, pitch: 2.50337564158857e-05, yaw: 0.00040111177435267123}
  tuned_ci95: {x: 0.6218669777151012, y: 0.3309444882217036, z: 3.9728940911753604e-05, roll: 2.2226443667964084e-07, pitch: 2.9616793799675906e-07, yaw: 0.00011387115210883384}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.8902794750315333, 1.018792441119639, 1.4892128529236153, 1.0923333389746457, 0.8227547648966734, 1.213047004165512, 2.832273410988262, 0.6966419608175429, 0.7975042430766868, 1.6654363035275193, 1.2293169344197683, 0.78315449309483, 0.7005936978481394, 1.1061028942794364, 0.8356286842779692, 2.974558668679773, 1.7569766717163764, 0.5704799183952344, 6.315102396083794, 0.3981358669019277]
  y: [0.6274909077072252, 1.2287525662075105, 1.4657214045329516, 0.6124590643040134, 1.0633115275506317, 1.2403356460909039, 1.4194489920170705, 1.1671894581668318, 1.120118055713363, 2.146392600633972, 1.4830673801963048, 1.4665207347228764, 0.7418200951871561, 1.4824808328013663, 1.3241835399447635, 1.6068728639599612, 1.3563882860086152, 1.4917694404712223, 3.901673971865356, 0.5854956491618717]
values:
  "Q.ax": 0.18773011842485718
  "Q.ay": 0.19391485260358313
  "Q.az": 0.18392949479500553
  "Q.pitch": 5.375789018797189
  "Q.roll": 5.122085117723386
  "Q.vpitch": 0.18580918960240797
  "Q.vroll": 0.18580917759508722
  "Q.vx": 1.3815111691616249
  "Q.vy": 2.6357712806872287
  "Q.vyaw": 0.18580919429470982
  "Q.vz": 0.0298735042956878
  "Q.x": 14.701098165418706
  "Q.y": 1.0003425106940982e-08
  "Q.yaw": 0.23452383221176856
  "Q.z": 1.5619834510703539e-07
  "R.imu0.angular_velocity": 1.174841593974113
  "R.imu0.linear_acceleration": 1.04241309741174
  "R.imu0.orientation": 0.0015270053312646979
  "R.pose0": 73.10387561114361
  "R.pose1": 388.59725741257216
