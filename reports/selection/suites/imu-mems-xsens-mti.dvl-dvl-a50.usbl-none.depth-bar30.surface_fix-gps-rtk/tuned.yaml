# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk"
filter: "filter.yaml"
period: 1800
seeds:
  training: [101, 102]
  validation: {first: 1001, count: 10}
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 20
  evaluations: 56
objective:
  training_before: 10.276254299771203
  training_after: 5.721322469632652
validation_mse:
  configured: {x: 2.837343404705924, y: 47.97118130025406, z: 0.00019165585094440147, roll: 2.476738072459753e-05, pitch: 2.4810497752401265e-05, yaw: 0.0004487065072718981}
  tuned: {x: 1.1395275763814836, y: 46.58314828189929, z: 5.465385825172628e-05, roll: 2.452146192637869e-05, pitch: 2.452839496971378e-05, yaw: 0.0004484523529969583}
  tuned_ci95: {x: 0.8831797756823833, y: 35.71226969426269, z: 2.956702542374045e-06, roll: 9.606096742532318e-08, pitch: 1.1368479951934062e-07, yaw: 0.00023455523486266386}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.08910411771294811, 0.4938013329409181, 0.3306514223431421, 3.622008315915378, 0.1752407981427758, 1.147609140662831, 1.321499114216938, 0.6150813504554671, 3.0787861909207224, 0.5214939805037165]
  y: [5.225871690751455, 4.871179132859483, 22.359600149924603, 77.08277876638871, 43.2298058389279, 149.1812238795946, 0.8914472591405364, 0.7989136259628347, 94.49380055072884, 67.69686192471399]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 83.86568051801065, feasible: false}
values:
  "Q.ax": 0.1911227082994539
  "Q.ay": 0.19819270881340975
  "Q.az": 0.19215577491210775
  "Q.pitch": 0.1735661110834609
  "Q.roll": 0.1877522140865203
  "Q.vpitch": 0.19215412455944905
  "Q.vroll": 0.19216919286751985
  "Q.vx": 0.023474347942545853
  "Q.vy": 0.021109378892487964
  "Q.vyaw": 0.1921600198781963
  "Q.vz": 0.28597813150997015
  "Q.x": 0.0007428735233006186
  "Q.y": 0.00073540037019379
  "Q.yaw": 0.17950767917656138
  "Q.z": 0.0010000582409625308
  "R.imu0.angular_velocity": 1.148681622972592
  "R.imu0.linear_acceleration": 1.1200644474922348
  "R.imu0.orientation": 1.3944792300450983
  "R.pose0": 140.75377162230805
  "R.pose2": 0.010828271645274693
  "R.twist0": 78.44003259367776
