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
  converged: false
  iterations: 20
  evaluations: 93
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 3.9082622266342395, converged: false, iterations: 20, evaluations: 93, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 1.1495561276792978e-05, at_first_optimum: 1.2514243181853648e-06, frozen: false}
    "Q.y": {at_start: 3.236537705823322e-05, at_first_optimum: 9.236328140510633e-07, frozen: false}
    "Q.z": {at_start: 4.702664750214424e-05, at_first_optimum: 9.579717593722478e-07, frozen: false}
    "Q.roll": {at_start: 1.2656174699130936e-06, at_first_optimum: 1.4652586646626064e-05, frozen: false}
    "Q.pitch": {at_start: -3.868705857950322e-06, at_first_optimum: -3.0299954002655516e-06, frozen: false}
    "Q.yaw": {at_start: -1.1270316558511194e-06, at_first_optimum: -1.0023155289628e-06, frozen: false}
    "Q.vx": {at_start: 0.07192237234431892, at_first_optimum: -6.320955999379282e-05, frozen: false}
    "Q.vy": {at_start: 0.08852240928226497, at_first_optimum: -0.0005491623708014055, frozen: false}
    "Q.vz": {at_start: 0.00015345443867018554, at_first_optimum: 6.1468732984301766e-06, frozen: false}
    "Q.vroll": {at_start: 6.701193411743279e-13, at_first_optimum: 3.3285907682878555e-12, frozen: true}
    "Q.vpitch": {at_start: -3.1168338281732275e-13, at_first_optimum: -3.0047807679819286e-13, frozen: true}
    "Q.vyaw": {at_start: -2.11139928822881e-14, at_first_optimum: -6.279641305202385e-14, frozen: true}
    "Q.ax": {at_start: 1.2343927782476562e-09, at_first_optimum: 2.8536710096342963e-09, frozen: true}
    "Q.ay": {at_start: 2.3291528235257206e-09, at_first_optimum: 8.930645707369744e-09, frozen: true}
    "Q.az": {at_start: 6.530282469793286e-11, at_first_optimum: 3.181320981653288e-10, frozen: true}
    "R.imu0.orientation": {at_start: 4.940632729467161e-06, at_first_optimum: -1.0211168115679173e-05, frozen: false}
    "R.imu0.angular_velocity": {at_start: -3.798454242095611e-13, at_first_optimum: -2.5400258040597403e-12, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 9.950865684954251e-08, at_first_optimum: -1.2411020626515822e-08, frozen: true}
    "R.pose0": {at_start: 0.00022929254030781485, at_first_optimum: 1.8331626562019964e-05, frozen: false}
    "R.pose1": {at_start: -0.16091972987717684, at_first_optimum: 0.0005843514408255998, frozen: false}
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
