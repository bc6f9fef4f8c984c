# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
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
  evaluations: 72
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 0.7115621362781072, converged: false, iterations: 20, evaluations: 72, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0.010066787552159766, at_first_optimum: 9.116577536264578e-05, frozen: false}
    "Q.y": {at_start: 0.004504771816329146, at_first_optimum: 0.001782006087270994, frozen: false}
    "Q.z": {at_start: -1.980701003753662e-05, at_first_optimum: 1.802607686002042e-05, frozen: false}
    "Q.roll": {at_start: 1.1291654314240548e-06, at_first_optimum: -1.0240619924106848e-07, frozen: false}
    "Q.pitch": {at_start: 2.1935608261530314e-06, at_first_optimum: 8.2694821397736e-05, frozen: false}
    "Q.yaw": {at_start: 2.9156573962522726e-06, at_first_optimum: 8.163724164809488e-05, frozen: false}
    "Q.vx": {at_start: 0.05461879500750675, at_first_optimum: 0.0006104566858752268, frozen: false}
    "Q.vy": {at_start: 0.03490912664843371, at_first_optimum: 8.00223909595597e-05, frozen: false}
    "Q.vz": {at_start: -0.0001327154140510962, at_first_optimum: 1.0549525551684716e-05, frozen: false}
    "Q.vroll": {at_start: -3.8705619254283656e-11, at_first_optimum: -1.4032489583442624e-11, frozen: true}
    "Q.vpitch": {at_start: -1.1028965888553745e-11, at_first_optimum: 1.5792836756810363e-09, frozen: true}
    "Q.vyaw": {at_start: 1.6697638166648418e-10, at_first_optimum: 7.046338208537859e-10, frozen: true}
    "Q.ax": {at_start: 1.1186210663308745e-07, at_first_optimum: -6.808663407856142e-07, frozen: true}
    "Q.ay": {at_start: 3.1110805431763677e-08, at_first_optimum: -2.213284853515411e-07, frozen: true}
    "Q.az": {at_start: 2.5253846292342286e-11, at_first_optimum: 1.5746459498211223e-10, frozen: true}
    "R.imu0.orientation": {at_start: -6.212200165465661e-06, at_first_optimum: -0.0001643434687680364, frozen: false}
    "R.imu0.angular_velocity": {at_start: -1.172850205384717e-10, at_first_optimum: -2.269488022553706e-09, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -1.377969410289256e-07, at_first_optimum: 9.71621009187667e-07, frozen: true}
    "R.pose0": {at_start: -0.0005206044677511871, at_first_optimum: -8.998989670611796e-05, frozen: false}
    "R.twist0": {at_start: 0.0003106969487869605, at_first_optimum: -0.00031893328188905065, frozen: false}
    "R.pose1": {at_start: -0.10373708235084689, at_first_optimum: -0.0021832540150929893, frozen: false}
objective:
  training_before: 1.5243540717309512
  training_after: 0.7115621362781072
validation_mse:
  configured: {x: 1.0718912568602388, y: 0.8472153830687841, z: 0.00019155267789420488, roll: 2.476549469630138e-05, pitch: 2.4803574637921075e-05, yaw: 0.0004406359778098361}
  tuned: {x: 0.7951159597069911, y: 0.5692751064317655, z: 5.963289463157374e-05, roll: 2.4162421533304146e-05, pitch: 2.4009583811274403e-05, yaw: 0.00043987913328398504}
  tuned_ci95: {x: 0.5660646982575501, y: 0.1044797829715187, z: 1.6407724064582788e-06, roll: 9.961416017595004e-08, pitch: 1.2156138364570798e-07, yaw: 0.0002255072645028179}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.24574150113526574, 0.3535838218325166, 0.2618503354248221, 2.5489070080657905, 0.08143682566156826, 1.0373883427191986, 1.733149010784692, 0.45483396425949196, 0.892304954305819, 0.3419638328807461]
  y: [0.4752337811251409, 0.7084766285801162, 0.4857465827154621, 0.7731453873235254, 0.3649005856806658, 0.6545622292552542, 0.3766317728380517, 0.5021351203289841, 0.7059246667246082, 0.6459943097458458]
values:
  "Q.ax": 0.145189956449105
  "Q.ay": 0.14490051732854103
  "Q.az": 0.1447732563398692
  "Q.pitch": 0.1157369314557631
  "Q.roll": 0.1446783430835922
  "Q.vpitch": 0.1447723817173893
  "Q.vroll": 0.14477336470177155
  "Q.vx": 0.0011237579539428023
  "Q.vy": 0.018227310597753652
  "Q.vyaw": 0.1447729190656053
  "Q.vz": 0.05702229213239449
  "Q.x": 6.5075091092942735e-06
  "Q.y": 0.11272278632529754
  "Q.yaw": 0.11629987257075752
  "Q.z": 0.000925468136559309
  "R.imu0.angular_velocity": 1.254646761860932
  "R.imu0.linear_acceleration": 1.2500731718861422
  "R.imu0.orientation": 1.9671938731213594
  "R.pose0": 17.465136047966805
  "R.pose1": 51.783256314535194
  "R.twist0": 6.533477298723737
