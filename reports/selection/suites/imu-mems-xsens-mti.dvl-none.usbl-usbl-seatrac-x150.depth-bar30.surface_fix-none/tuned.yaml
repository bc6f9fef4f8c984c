# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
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
    - {origin: configured, value: 1.7169143334330235, converged: false, iterations: 20, evaluations: 76, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 9.089585282362955e-06, at_first_optimum: 3.934303906105332e-06, frozen: false}
    "Q.y": {at_start: 2.466413833475034e-05, at_first_optimum: 4.687176772546732e-06, frozen: false}
    "Q.z": {at_start: 1.928699430604601e-05, at_first_optimum: 2.2437891451287258e-07, frozen: false}
    "Q.roll": {at_start: 1.9522280772300682e-07, at_first_optimum: 1.0530688786781647e-07, frozen: true}
    "Q.pitch": {at_start: -3.904850422973843e-07, at_first_optimum: -4.6794032920850915e-08, frozen: true}
    "Q.yaw": {at_start: -7.207416946530527e-08, at_first_optimum: -1.01402464076099e-07, frozen: true}
    "Q.vx": {at_start: 0.08486982939805544, at_first_optimum: -0.0002087439486279411, frozen: false}
    "Q.vy": {at_start: 0.13008559739459896, at_first_optimum: 0.0009834369459545802, frozen: false}
    "Q.vz": {at_start: 6.932283895993341e-05, at_first_optimum: 3.2029559844235586e-07, frozen: false}
    "Q.vroll": {at_start: 5.0309805775117626e-15, at_first_optimum: 1.7535374921372933e-15, frozen: true}
    "Q.vpitch": {at_start: -4.6884603039183956e-15, at_first_optimum: -5.755446324661332e-17, frozen: true}
    "Q.vyaw": {at_start: -2.3388649017838515e-16, at_first_optimum: -2.255431806306173e-16, frozen: true}
    "Q.ax": {at_start: 4.202997531837724e-11, at_first_optimum: 6.24875988544592e-10, frozen: true}
    "Q.ay": {at_start: 4.35517132626616e-11, at_first_optimum: 1.5117871659978438e-09, frozen: true}
    "Q.az": {at_start: 8.472714767313966e-13, at_first_optimum: -6.665237594608327e-13, frozen: true}
    "R.imu0.orientation": {at_start: 4.3169743324135954e-07, at_first_optimum: 4.996204149327861e-08, frozen: true}
    "R.imu0.angular_velocity": {at_start: -1.5225136971924926e-14, at_first_optimum: 1.6563556237261156e-15, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 1.1851815001464609e-08, at_first_optimum: -3.3538848473770776e-09, frozen: true}
    "R.pose0": {at_start: 7.941493549706972e-05, at_first_optimum: -1.0181885576970342e-05, frozen: false}
    "R.pose1": {at_start: -0.21515738157314354, at_first_optimum: -0.0007736841714466162, frozen: false}
objective:
  training_before: 4.236621830736232
  training_after: 1.7169143334330235
validation_mse:
  configured: {x: 2.1470558039120347, y: 2.3674017956993625, z: 0.0005022251466406341, roll: 2.476549446474899e-05, pitch: 2.4803574521800186e-05, yaw: 0.00044063597790813786}
  tuned: {x: 1.4857791454515872, y: 1.0301567810921863, z: 0.0002145684778819074, roll: 2.464194578630822e-05, pitch: 2.4693453568253e-05, yaw: 0.00044053233383817096}
  tuned_ci95: {x: 0.6780006809413168, y: 0.11457667203594506, z: 1.659472842550213e-05, roll: 1.0172766000623646e-07, pitch: 1.2480236722951966e-07, yaw: 0.00022548108976478055}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.931185592948362, 1.8240070713463579, 1.6793194344285334, 1.379920524054525, 0.9625814420732804, 0.8413787190064507, 4.011564210997087, 0.9101939690128529, 1.1478952986414719, 1.169745192006952]
  y: [0.9626788480466443, 0.9090349308463659, 1.0575887741990897, 0.9145303535050092, 0.8786773806180449, 1.0417958301539765, 1.2528084558119115, 0.8807101181410104, 1.0542676882484976, 1.349475431351311]
values:
  "Q.ax": 0.22007235810332987
  "Q.ay": 0.22005625124986897
  "Q.az": 0.2200833912629488
  "Q.pitch": 0.22041762918145463
  "Q.roll": 0.21119924064199966
  "Q.vpitch": 0.2200833569791126
  "Q.vroll": 0.22008335684081667
  "Q.vx": 0.011277445502177175
  "Q.vy": 0.07518279203724415
  "Q.vyaw": 0.22008335697424733
  "Q.vz": 0.1036661322785833
  "Q.x": 0.0004691367479021243
  "Q.y": 0.0002280837769765787
  "Q.yaw": 0.22190456864247066
  "Q.z": 0.0012203949638884542
  "R.imu0.angular_velocity": 1.1010490793780177
  "R.imu0.linear_acceleration": 1.1013218464429486
  "R.imu0.orientation": 1.135154477398073
  "R.pose0": 58.868752256083205
  "R.pose1": 15.931629522332388
