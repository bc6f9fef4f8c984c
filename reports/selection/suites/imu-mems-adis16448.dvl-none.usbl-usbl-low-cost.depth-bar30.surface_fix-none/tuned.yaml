# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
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
  evaluations: 99
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 10.119605681908343, converged: false, iterations: 20, evaluations: 99, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -3.1734813865016894e-06, at_first_optimum: -8.00573973460134e-06, frozen: false}
    "Q.y": {at_start: 1.061964910746372e-05, at_first_optimum: 1.3033236465166637e-06, frozen: false}
    "Q.z": {at_start: 1.4009488525179915e-05, at_first_optimum: -5.630692753805174e-06, frozen: false}
    "Q.roll": {at_start: 6.872610122611094e-06, at_first_optimum: 0.00044135370480449636, frozen: false}
    "Q.pitch": {at_start: -6.874999216936097e-08, at_first_optimum: 5.765263306309774e-05, frozen: false}
    "Q.yaw": {at_start: -7.185871979912562e-07, at_first_optimum: -3.8076546930985475e-06, frozen: false}
    "Q.vx": {at_start: 0.026720326161204008, at_first_optimum: 0.004161682326009857, frozen: false}
    "Q.vy": {at_start: -0.0014043381572886198, at_first_optimum: -0.0030890143156560627, frozen: false}
    "Q.vz": {at_start: 0.00016439931311956516, at_first_optimum: -0.00030543427356373963, frozen: false}
    "Q.vroll": {at_start: 6.090538864360473e-13, at_first_optimum: 6.383689453381519e-11, frozen: true}
    "Q.vpitch": {at_start: -8.046721603440674e-13, at_first_optimum: -1.1857857992047028e-11, frozen: true}
    "Q.vyaw": {at_start: 3.975503722918767e-14, at_first_optimum: 2.783263263091317e-13, frozen: true}
    "Q.ax": {at_start: 1.8531834198406577e-09, at_first_optimum: 2.3778725477448022e-09, frozen: true}
    "Q.ay": {at_start: 5.885875556198208e-09, at_first_optimum: 6.454035633328615e-09, frozen: true}
    "Q.az": {at_start: -2.1506183185928066e-10, at_first_optimum: -1.0356806107025254e-10, frozen: true}
    "R.imu0.orientation": {at_start: -5.869468440750207e-06, at_first_optimum: -0.0017285381588399774, frozen: false}
    "R.imu0.angular_velocity": {at_start: 2.6188694339702265e-13, at_first_optimum: 1.0113349312446047e-10, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 9.085338215416504e-09, at_first_optimum: -8.08292703302333e-09, frozen: true}
    "R.pose0": {at_start: -0.00044168750738204124, at_first_optimum: -2.3404761898923517e-05, frozen: false}
    "R.pose1": {at_start: -0.025060387996948166, at_first_optimum: 0.0005018427107430403, frozen: false}
objective:
  training_before: 10.297515503075282
  training_after: 10.119605681908343
validation_mse:
  configured: {x: 5.680765381415304, y: 6.115473660508958, z: 0.0005325423865461425, roll: 9.671381669271368e-05, pitch: 9.685677994841328e-05, yaw: 0.0077441244695472715}
  tuned: {x: 6.132629611373931, y: 6.095123755346337, z: 0.0005154431376271384, roll: 1.7758477466007265e-05, pitch: 7.575524396290833e-05, yaw: 0.007725397753360307}
  tuned_ci95: {x: 1.7925952992020573, y: 0.5665599406504978, z: 2.835661756012191e-05, roll: 1.3143482001854218e-07, pitch: 3.858484708824456e-07, yaw: 0.004134642063617123}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [6.459517912824238, 4.894070894297542, 7.074703426665545, 3.9804502645968083, 7.086167143494962, 4.484719397770876, 12.48722620263449, 4.087287682608156, 5.227245309271493, 5.544907879575196]
  y: [6.352774678281156, 5.565762598202514, 5.894780062126488, 6.368551348752562, 4.917950711383156, 6.12087053226448, 6.162313139826545, 5.791761082496479, 5.783066781656244, 7.993406618473743]
values:
  "Q.ax": 0.2869724859552078
  "Q.ay": 0.2867522105940995
  "Q.az": 0.2871288818169096
  "Q.pitch": 0.3475318925577084
  "Q.roll": 0.008331065830698476
  "Q.vpitch": 0.28712411953336453
  "Q.vroll": 0.2871239594797709
  "Q.vx": 0.6135687047745346
  "Q.vy": 1.610723542243973
  "Q.vyaw": 0.2871240572131241
  "Q.vz": 0.12321760941269211
  "Q.x": 0.0032268700779265625
  "Q.y": 0.00041530947472328156
  "Q.yaw": 0.3551383583582829
  "Q.z": 5.5534610913022766e-05
  "R.imu0.angular_velocity": 1.0137623628856454
  "R.imu0.linear_acceleration": 1.0156263762755284
  "R.imu0.orientation": 12.917122079516313
  "R.pose0": 1.339336733944594
  "R.pose1": 3.3109822740285195
