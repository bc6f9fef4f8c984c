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
  iterations: 20
  evaluations: 99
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
