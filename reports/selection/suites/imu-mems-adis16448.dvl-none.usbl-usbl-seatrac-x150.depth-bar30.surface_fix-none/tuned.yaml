# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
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
  evaluations: 93
objective:
  training_before: 4.452374337928681
  training_after: 3.9082622266342395
validation_mse:
  configured: {x: 2.3071585605768363, y: 2.511616828210254, z: 0.0005325073960156289, roll: 9.671382504930669e-05, pitch: 9.685677813996334e-05, yaw: 0.00774412447092114}
  tuned: {x: 2.4433713865992033, y: 2.2403615407851647, z: 0.00048369257476768525, roll: 9.154028228564414e-05, pitch: 9.78295195024983e-05, yaw: 0.007743968084447872}
  tuned_ci95: {x: 0.8653504008001609, y: 0.3502431834283511, z: 6.268351879904716e-05, roll: 3.758767443102756e-07, pitch: 4.947855740652988e-07, yaw: 0.00413261458911914}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [1.6139091490025617, 2.524305650719715, 2.6300299687166238, 2.282506648729157, 1.8084831565900772, 1.673660226713766, 5.729286202075228, 1.721494621219264, 2.1735016946075287, 2.276536547618106]
  y: [2.4794945425548085, 1.9587429666392309, 2.0635942304725368, 1.9535317910310106, 1.9276676634672445, 2.230504135204731, 2.2880840589698987, 1.8998611492225703, 2.072185973922978, 3.5299488963666388]
values:
  "Q.ax": 0.2672161718336635
  "Q.ay": 0.2670228313938178
  "Q.az": 0.26729837003233325
  "Q.pitch": 0.46998862155801635
  "Q.roll": 0.11243435856784685
  "Q.vpitch": 0.267307629647711
  "Q.vroll": 0.26730756326158606
  "Q.vx": 0.6570087489160318
  "Q.vy": 1.474449508338126
  "Q.vyaw": 0.2673076156715099
  "Q.vz": 0.20605946681815526
  "Q.x": 0.0002902080737866105
  "Q.y": 9.732646216069949e-05
  "Q.yaw": 0.3040365552348658
  "Q.z": 9.76821537323405e-05
  "R.imu0.angular_velocity": 1.036469941113906
  "R.imu0.linear_acceleration": 1.0379966842410115
  "R.imu0.orientation": 1.070869436079348
  "R.pose0": 4.801231759205987
  "R.pose1": 8.110007429672416
