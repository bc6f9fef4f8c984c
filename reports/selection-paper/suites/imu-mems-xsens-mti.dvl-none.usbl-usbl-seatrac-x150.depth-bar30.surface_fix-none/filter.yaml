# navtune filter configuration tuned by study 'paper: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [14.701098165418706, 1.0003425106940982e-08, 1.5619834510703539e-07, 5.122085117723386, 5.375789018797189, 0.23452383221176856, 1.3815111691616249, 2.6357712806872287, 0.0298735042956878, 0.18580917759508722, 0.18580918960240797, 0.18580919429470982, 0.18773011842485718, 0.19391485260358313, 0.18392949479500553]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [3.8175133281617447e-08, 3.8175133281617447e-08, 3.8175133281617447e-08, 1.7535108666950814e-08, 1.7535108666950814e-08, 1.7535108666950814e-08, 1.443594367434571e-06, 1.443594367434571e-06, 1.443594367434571e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.06841722805692049]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [1015.7470257517828, 1015.7470257517828, 2.6138810976562508]
