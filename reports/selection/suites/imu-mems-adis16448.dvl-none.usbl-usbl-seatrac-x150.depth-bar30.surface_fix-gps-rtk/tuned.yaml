# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 100
objective:
  training_before: 4.438938045753126
  training_after: 3.8960120760281507
validation_mse:
  configured: {x: 2.291080844942951, y: 2.478936829154342, z: 0.0005327529572410757, roll: 9.672132312642207e-05, pitch: 9.688350150797058e-05, yaw: 0.007814200243532224}
  tuned: {x: 2.4230949665265578, y: 2.1964424584915974, z: 0.0005015475167172346, roll: 9.694727886430164e-05, pitch: 9.960433681113702e-05, yaw: 0.007816057847904408}
  tuned_ci95: {x: 0.8579591420967135, y: 0.2989414810015296, z: 0.00011460572662393296, roll: 3.797670856400564e-07, pitch: 4.6061467476212404e-07, yaw: 0.004203532477491058}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [1.6057548054929647, 2.39453747831548, 2.760957488791737, 2.223101717872201, 1.8340553868416392, 1.6898156871310024, 5.678708600849379, 1.7107092122913328, 2.159804932832327, 2.1735043548475144]
  y: [2.4280253036982473, 1.9044827038811096, 2.0461299479214703, 1.9225541071480823, 1.9919512865412328, 2.119181564030549, 2.3427056386304015, 1.9346914213712232, 2.001457665169665, 3.273244946523994]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 5.555543672640718, feasible: false}
values:
  "Q.ax": 0.31298306521699626
  "Q.ay": 0.3129685160767719
  "Q.az": 0.313022496843844
  "Q.pitch": 0.9466812702063785
  "Q.roll": 0.14149544088301824
  "Q.vpitch": 0.3130259324321572
  "Q.vroll": 0.31302580155090237
  "Q.vx": 0.40798750963657276
  "Q.vy": 0.9620541599215614
  "Q.vyaw": 0.3130259037028112
  "Q.vz": 0.09580235072941713
  "Q.x": 0.0002476749711570949
  "Q.y": 3.28293264426319e-05
  "Q.yaw": 0.38095377604792513
  "Q.z": 0.00011786538392314513
  "R.imu0.angular_velocity": 0.9872744369945085
  "R.imu0.linear_acceleration": 0.9876180702733818
  "R.imu0.orientation": 0.43655606250581874
  "R.pose0": 3.942779910001722
  "R.pose1": 5.354645953546473
  "R.pose2": 50.30166014691639
