# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"
filter: "filter.yaml"
period: 1800
seeds:
  training: [101, 102]
  validation: {first: 1001, count: 10}
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  converged: false
  iterations: 20
  evaluations: 65
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 1.9122616679804199, converged: false, iterations: 20, evaluations: 65, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0.004954404283183602, at_first_optimum: 1.1112359854842987e-08, frozen: false}
    "Q.y": {at_start: -0.10840648581496888, at_first_optimum: 4.057448632655788e-06, frozen: false}
    "Q.z": {at_start: -3.502947114814536e-05, at_first_optimum: 0.00021911810885082874, frozen: false}
    "Q.roll": {at_start: 2.7437506505420962e-06, at_first_optimum: 3.582140573851002e-05, frozen: false}
    "Q.pitch": {at_start: 1.7178169784885892e-05, at_first_optimum: 8.063575168176007e-05, frozen: false}
    "Q.yaw": {at_start: 2.03115763672461e-05, at_first_optimum: 0.00010294935732209656, frozen: false}
    "Q.vx": {at_start: 0.03250339599861655, at_first_optimum: -0.00025264026577797807, frozen: false}
    "Q.vy": {at_start: -0.18936690378261503, at_first_optimum: -0.002973319300191637, frozen: false}
    "Q.vz": {at_start: -0.00013366133530466905, at_first_optimum: -0.001046027068283023, frozen: false}
    "Q.vroll": {at_start: -1.8449698598251242e-09, at_first_optimum: -9.990600907053272e-10, frozen: true}
    "Q.vpitch": {at_start: -1.5578337536391304e-10, at_first_optimum: -1.2006960388873982e-09, frozen: true}
    "Q.vyaw": {at_start: 6.157743952053526e-10, at_first_optimum: 1.5337656810165015e-09, frozen: true}
    "Q.ax": {at_start: 1.211736129063547e-06, at_first_optimum: 3.4373659640241948e-06, frozen: false}
    "Q.ay": {at_start: -4.342679425875837e-07, at_first_optimum: 4.28274692596605e-07, frozen: true}
    "Q.az": {at_start: -2.678730288688912e-10, at_first_optimum: 1.4694685919199108e-08, frozen: true}
    "R.imu0.orientation": {at_start: -9.897577896580171e-05, at_first_optimum: -0.0002965661657783008, frozen: false}
    "R.imu0.angular_velocity": {at_start: 1.3852815033821553e-09, at_first_optimum: 6.713898431207219e-10, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -8.700270269733616e-07, at_first_optimum: -3.885743708840939e-06, frozen: false}
    "R.pose0": {at_start: -0.0006948688393063514, at_first_optimum: -0.00020446865595973043, frozen: false}
    "R.twist0": {at_start: -0.0020666120025596762, at_first_optimum: 4.7923768066004015e-06, frozen: false}
    "R.pose1": {at_start: 0.26342902265751755, at_first_optimum: 0.00438939036544776, frozen: false}
    "R.pose2": {at_start: -0.0001244265808748736, at_first_optimum: -6.3749045456421e-05, frozen: false}
objective:
  training_before: 2.740836481063105
  training_after: 1.9122616679804199
validation_mse:
  configured: {x: 1.1334018437323925, y: 2.152873270424656, z: 0.00019468144201383579, roll: 9.672132565123349e-05, pitch: 9.688350143172535e-05, yaw: 0.007814200213782919}
  tuned: {x: 1.0462214218668078, y: 1.4716562658373524, z: 0.00033482257496979587, roll: 4.752678005150246e-05, pitch: 3.484658003293462e-05, yaw: 0.007766738985387667}
  tuned_ci95: {x: 0.41536976245723534, y: 0.24242408217768255, z: 0.00017625133012854542, roll: 1.8750425035685216e-07, pitch: 1.5883683619510604e-07, yaw: 0.0042132529254701925}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.6251861936567329, 0.9043336034071435, 0.878607876116926, 1.2560630970709388, 0.8350848115118729, 0.8115953757068486, 2.55474671372758, 1.1477677384638452, 0.4310620021060383, 1.0177668069001504]
  y: [1.0537897242007301, 1.6945220867159494, 1.347628523847054, 2.0361644363679225, 1.1635121144465712, 1.6590779982757358, 1.1260761331461167, 1.1723389387324619, 1.7527590912809723, 1.7106936113600089]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 2.945390711021097, feasible: false}
values:
  "Q.ax": 0.20798358477473247
  "Q.ay": 0.22013010660939766
  "Q.az": 0.2218292793251042
  "Q.pitch": 0.08010816605732088
  "Q.roll": 0.17018540934241894
  "Q.vpitch": 0.22186179565413897
  "Q.vroll": 0.22186050558434003
  "Q.vx": 0.5983549934307123
  "Q.vy": 99.99998275034045
  "Q.vyaw": 0.22184962905376002
  "Q.vz": 0.1665781004358506
  "Q.x": 9.999999999999982e-09
  "Q.y": 7.231510924447864e-05
  "Q.yaw": 0.1167947556253903
  "Q.z": 0.00017334680822790315
  "R.imu0.angular_velocity": 1.0986211102577308
  "R.imu0.linear_acceleration": 1.1819469991033136
  "R.imu0.orientation": 29.046437016697972
  "R.pose0": 133.73633273272944
  "R.pose1": 23.211454742085103
  "R.pose2": 1.9534445342221272
  "R.twist0": 0.08716668037074943
