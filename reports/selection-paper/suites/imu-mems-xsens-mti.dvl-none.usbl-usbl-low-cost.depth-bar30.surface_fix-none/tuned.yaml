# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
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
  evaluations: 333
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 5.666901526449403, converged: false, iterations: 60, evaluations: 333, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -5.5633078642867955e-06, at_first_optimum: -3.7373980294268574e-05, frozen: false}
    "Q.y": {at_start: -3.1886095577635596e-06, at_first_optimum: 7.690911546281644e-05, frozen: false}
    "Q.z": {at_start: 0.0001254578478575269, at_first_optimum: 0.009310546237575717, frozen: false}
    "Q.roll": {at_start: -4.867110493737827e-06, at_first_optimum: -0.026076563507819582, frozen: false}
    "Q.pitch": {at_start: -3.2865101154218073e-06, at_first_optimum: 0.00023296444394108208, frozen: false}
    "Q.yaw": {at_start: -5.157606418169112e-08, at_first_optimum: 5.9337975920497814e-05, frozen: false}
    "Q.vx": {at_start: 0.02528475708681392, at_first_optimum: 0.005651347828033618, frozen: false}
    "Q.vy": {at_start: 0.051897688123154366, at_first_optimum: -0.008894418328965956, frozen: false}
    "Q.vz": {at_start: 0.0004678989818941898, at_first_optimum: 0.028656834561777943, frozen: false}
    "Q.vroll": {at_start: -2.1946092259151145e-14, at_first_optimum: -8.245963616890236e-11, frozen: true}
    "Q.vpitch": {at_start: -2.1095854084764778e-14, at_first_optimum: -4.29877867336012e-10, frozen: true}
    "Q.vyaw": {at_start: -8.252511809939745e-16, at_first_optimum: 1.3831521789286725e-10, frozen: true}
    "Q.ax": {at_start: 2.9796854276909915e-10, at_first_optimum: -4.3730556525886933e-10, frozen: true}
    "Q.ay": {at_start: 3.3194912445136585e-10, at_first_optimum: 2.048148767610531e-07, frozen: true}
    "Q.az": {at_start: -6.661609551706259e-12, at_first_optimum: -1.0404191837986591e-09, frozen: true}
    "R.imu0.orientation": {at_start: 8.38401900696202e-06, at_first_optimum: -0.011282185164240267, frozen: false}
    "R.imu0.angular_velocity": {at_start: 5.399089891887636e-13, at_first_optimum: 2.274225112337847e-08, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 3.548882890589593e-09, at_first_optimum: -5.196423120998074e-07, frozen: true}
    "R.pose0": {at_start: 0.0006059376030808177, at_first_optimum: 0.03350466023920461, frozen: false}
    "R.pose1": {at_start: -0.07837317095239747, at_first_optimum: -0.03120186672901986, frozen: false}
objective:
  training_before: 13.587925715390913
  training_after: 5.666901526449403
validation_mse:
  configured: {x: 3.407509906470172, y: 8.861461975509823, z: 0.0005042938142257318, roll: 2.4698649999606988e-05, pitch: 2.4827389647060166e-05, yaw: 0.0004009090187057199}
  tuned: {x: 2.857175216303232, y: 3.5145070490059696, z: 0.0010550506842299638, roll: 8.303100351153641e-05, pitch: 0.00490320654611475, yaw: 0.0003789463637276396}
  tuned_ci95: {x: 1.0104090208646357, y: 1.027400081006742, z: 1.4640806002434214e-05, roll: 2.250074118080023e-05, pitch: 0.0029187959725173133, yaw: 0.00011951014264239511}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [2.408229335962809, 2.8416216095570452, 4.699255865596694, 1.080840808062555, 1.777285350326313, 3.293486219879225, 9.97715820699096, 1.0107428258513578, 1.3546695299663933, 3.394325176131664, 2.026767135684496, 0.6629041000659888, 1.1728277215222689, 2.147153453427233, 3.1241131707887253, 2.7982618037411875, 5.919219695860945, 1.7638129574389882, 4.313425854783617, 1.3774035044261765]
  y: [4.381818041440082, 3.6895177302931854, 3.786896684472948, 1.2012497371285373, 1.408707818662987, 2.1804734599193067, 6.218702591434362, 2.4593704045267257, 3.582856294207869, 3.6952296802509457, 5.003395784498291, 10.26885754757106, 1.5073322605721067, 2.347058913249413, 2.3333780254584493, 6.200939958145078, 2.8883485585169866, 1.5686641760234064, 4.123122906549308, 1.4442204071983449]
values:
  "Q.ax": 0.16672432168683218
  "Q.ay": 0.16692235901138622
  "Q.az": 0.16655819561851204
  "Q.pitch": 3.671147341028423e-06
  "Q.roll": 0.028333883954487153
  "Q.vpitch": 0.16656498362317068
  "Q.vroll": 0.16656491399192044
  "Q.vx": 0.018316414432910662
  "Q.vy": 0.0013003239592349082
  "Q.vyaw": 0.16656488036195594
  "Q.vz": 0.180123082212816
  "Q.x": 0.0007208854281652757
  "Q.y": 0.00048766679605521593
  "Q.yaw": 0.15166382164090048
  "Q.z": 0.0002763093380235596
  "R.imu0.angular_velocity": 1.2043784619250526
  "R.imu0.linear_acceleration": 1.1982457524314856
  "R.imu0.orientation": 10000.00000000001
  "R.pose0": 0.039844593762930765
  "R.pose1": 6.98931974949178
