# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk"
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
  evaluations: 81
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 1.7677508941312152, converged: false, iterations: 20, evaluations: 81, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 8.885383419321077e-06, at_first_optimum: 1.4735994751033273e-07, frozen: false}
    "Q.y": {at_start: 2.376744080219516e-05, at_first_optimum: 8.73757888569733e-06, frozen: false}
    "Q.z": {at_start: 1.3144448402970323e-05, at_first_optimum: -3.355895386267481e-06, frozen: false}
    "Q.roll": {at_start: 2.5298610582395977e-07, at_first_optimum: 7.227107334880345e-07, frozen: true}
    "Q.pitch": {at_start: -5.408452265011567e-07, at_first_optimum: -6.397165941248507e-07, frozen: true}
    "Q.yaw": {at_start: -7.034019651047265e-08, at_first_optimum: -1.216696223482251e-07, frozen: true}
    "Q.vx": {at_start: 0.08497372289451927, at_first_optimum: 0.0005291820558576073, frozen: false}
    "Q.vy": {at_start: 0.125138117741758, at_first_optimum: 0.0007015139918265795, frozen: false}
    "Q.vz": {at_start: 9.392532764242551e-05, at_first_optimum: 3.0281187592154372e-05, frozen: false}
    "Q.vroll": {at_start: 6.5896401983434255e-15, at_first_optimum: 4.645082997606186e-14, frozen: true}
    "Q.vpitch": {at_start: -6.557183466498238e-15, at_first_optimum: -8.974086989672829e-15, frozen: true}
    "Q.vyaw": {at_start: -7.902581221585376e-17, at_first_optimum: 5.255011598062445e-16, frozen: true}
    "Q.ax": {at_start: 1.9498503413804978e-11, at_first_optimum: 4.4747062724756036e-10, frozen: true}
    "Q.ay": {at_start: 2.2449979753674566e-11, at_first_optimum: 3.4627099947229304e-10, frozen: true}
    "Q.az": {at_start: 6.983973328620327e-13, at_first_optimum: -9.088749229169963e-12, frozen: true}
    "R.imu0.orientation": {at_start: 5.193829315958105e-07, at_first_optimum: 7.102679051565282e-08, frozen: true}
    "R.imu0.angular_velocity": {at_start: -8.026829437302431e-15, at_first_optimum: -4.1443909041867374e-14, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 1.1632195590266633e-08, at_first_optimum: 1.5866532527995796e-09, frozen: true}
    "R.pose0": {at_start: -4.809212218825787e-05, at_first_optimum: -3.973491228116171e-05, frozen: false}
    "R.pose1": {at_start: -0.21019634713087024, at_first_optimum: -0.0012090237693619726, frozen: false}
    "R.pose2": {at_start: -7.296832267944883e-06, at_first_optimum: -1.7782452759256783e-05, frozen: false}
objective:
  training_before: 4.230225304909489
  training_after: 1.7677508941312152
validation_mse:
  configured: {x: 2.1355299457812356, y: 2.344797387058128, z: 0.0005018896692822038, roll: 2.47673806978144e-05, pitch: 2.4810497747692663e-05, yaw: 0.0004487065072684539}
  tuned: {x: 1.4604795350506836, y: 1.0049526133185842, z: 0.0002708099253100444, roll: 2.461403535991021e-05, pitch: 2.4667269355357435e-05, yaw: 0.0004485663923173588}
  tuned_ci95: {x: 0.6502245964100235, y: 0.11216651691245974, z: 5.271478734017756e-06, roll: 9.642080401221654e-08, pitch: 1.1423468066733285e-07, yaw: 0.00023454977271716073}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.9071989633528241, 1.6814068814115661, 1.7422776924031402, 1.3559199702215925, 1.0296377463811284, 0.8557783162015589, 3.887755476602105, 0.8900707253623401, 1.1374258225886789, 1.1173237559819031]
  y: [0.9506031558375414, 0.8569130125623067, 1.0744571486900978, 0.9166786972525481, 0.8886451169948959, 0.9778324568372095, 1.311512135136375, 0.8472270988737449, 0.9958165778513957, 1.2298407331497272]
period_search:
  method: grid
  target_horizontal_mse: inf
  candidates:
    - {period: 1800, horizontal_upper: 3.195037453135083, feasible: false}
values:
  "Q.ax": 0.1963226280191311
  "Q.ay": 0.19632121653957263
  "Q.az": 0.19632418799810206
  "Q.pitch": 0.19918300952154758
  "Q.roll": 0.1933556958136682
  "Q.vpitch": 0.1963241555114553
  "Q.vroll": 0.19632415524640212
  "Q.vx": 0.008292234357236689
  "Q.vy": 0.05168852091621674
  "Q.vyaw": 0.1963241554599773
  "Q.vz": 0.015488386563240135
  "Q.x": 0.002115210685674858
  "Q.y": 0.0003344065201609485
  "Q.yaw": 0.19709510394802632
  "Q.z": 0.0008347548647246633
  "R.imu0.angular_velocity": 1.140659590241466
  "R.imu0.linear_acceleration": 1.140678571470087
  "R.imu0.orientation": 1.1353312244041847
  "R.pose0": 2.7633690002992632
  "R.pose1": 11.857163968743787
  "R.pose2": 66.1919266332612
