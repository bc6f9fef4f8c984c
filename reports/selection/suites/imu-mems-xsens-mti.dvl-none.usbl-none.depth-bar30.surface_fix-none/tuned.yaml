# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none"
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
  evaluations: 147
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 130239.67239055343, converged: false, iterations: 20, evaluations: 147, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.02990447712456033, at_first_optimum: -3.702418812734801, frozen: false}
    "Q.roll": {at_start: -0.0017472369931502228, at_first_optimum: 15.187210714036615, frozen: false}
    "Q.pitch": {at_start: -0.0007321575457218274, at_first_optimum: -0.43511568778794013, frozen: false}
    "Q.yaw": {at_start: -3.046875842864493e-07, at_first_optimum: -0.0002819025856662834, frozen: false}
    "Q.vx": {at_start: 0.23903271936498416, at_first_optimum: -0.07744832107585514, frozen: false}
    "Q.vy": {at_start: 0.45708565183010036, at_first_optimum: -18.018665461404908, frozen: false}
    "Q.vz": {at_start: 0.18696001904578352, at_first_optimum: 129.3833189441687, frozen: false}
    "Q.vroll": {at_start: -3.0952957642526856e-11, at_first_optimum: 0.00021763992607979504, frozen: false}
    "Q.vpitch": {at_start: 3.444641448981042e-12, at_first_optimum: 1.988589428290574e-06, frozen: false}
    "Q.vyaw": {at_start: 1.8325259323645838e-13, at_first_optimum: -7.991869673008147e-07, frozen: true}
    "Q.ax": {at_start: -1.5756586075624363e-08, at_first_optimum: -0.00020641175094809783, frozen: false}
    "Q.ay": {at_start: -1.145489469627286e-08, at_first_optimum: 1.2368152112488576e-06, frozen: false}
    "Q.az": {at_start: 8.776835376961187e-09, at_first_optimum: 0.00012534272655476808, frozen: false}
    "R.imu0.orientation": {at_start: 0.001586866241425584, at_first_optimum: -31.128678899255043, frozen: false}
    "R.imu0.angular_velocity": {at_start: 3.044129738087649e-11, at_first_optimum: -0.00017214348532898393, frozen: false}
    "R.imu0.linear_acceleration": {at_start: 1.0651874891316761e-07, at_first_optimum: 0.11783269318529876, frozen: false}
    "R.pose0": {at_start: -0.8522811704941742, at_first_optimum: -91.32571998659958, frozen: false}
objective:
  training_before: 2719554.325418112
  training_after: 130239.67239055343
validation_mse:
  configured: {x: 1138682.0991936796, y: 2358789.7040045448, z: 0.0005035575629684793, roll: 2.476549364132899e-05, pitch: 2.4803574641841082e-05, yaw: 0.00044063597789982897}
  tuned: {x: 193657.99909123435, y: 99986.3828056896, z: 0.0002483717363199955, roll: 3.2040993753447965e-06, pitch: 3.369784450492253e-06, yaw: 0.0004234135546342086}
  tuned_ci95: {x: 136083.58353952863, y: 60733.8761613223, z: 7.413502909609985e-05, roll: 1.7178185498765353e-06, pitch: 3.0172788434639406e-07, yaw: 0.00023082296688364874}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [40271.65065646574, 484784.5054301116, 141897.7025655704, 38985.9496302355, 61496.24238980028, 183395.49027319576, 517031.3252621596, 360912.4596199538, 25372.51303773123, 82432.15204711973]
  y: [89729.57536498341, 129845.06974327323, 22723.005633314013, 58594.1122301175, 11973.179117393316, 145011.20600871032, 28869.6982498007, 131981.83522626042, 299946.90700924036, 81189.23947380272]
values:
  "Q.ax": 0.0005874146239155425
  "Q.ay": 0.0005871142916678045
  "Q.az": 0.0005871468921613738
  "Q.pitch": 0.0009958342079857902
  "Q.roll": 0.00039100032119434805
  "Q.vpitch": 0.0005871627592204158
  "Q.vroll": 0.0005871596496521829
  "Q.vx": 0.00494874203388809
  "Q.vy": 0.2402122852089935
  "Q.vyaw": 0.0005871621638207536
  "Q.vz": 0.00012379976092061708
  "Q.x": 0.0009999999246325122
  "Q.y": 0.0009999999246325122
  "Q.yaw": 0.0005872660397150864
  "Q.z": 9.025114969403808e-05
  "R.imu0.angular_velocity": 4.071554928997098
  "R.imu0.linear_acceleration": 4.06827316689279
  "R.imu0.orientation": 15.173956283597734
  "R.pose0": 0.31686408464414373
