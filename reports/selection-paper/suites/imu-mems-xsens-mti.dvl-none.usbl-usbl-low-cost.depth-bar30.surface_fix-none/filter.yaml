# navtune filter configuration tuned by study 'paper: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0007208854281652757, 0.00048766679605521593, 0.0002763093380235596, 0.028333883954487153, 3.671147341028423e-06, 0.15166382164090048, 0.018316414432910662, 0.0013003239592349082, 0.180123082212816, 0.16656491399192044, 0.16656498362317068, 0.16656488036195594, 0.16672432168683218, 0.16692235901138622, 0.16655819561851204]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.2500000000000002, 0.2500000000000002, 0.2500000000000002, 1.7975961452430687e-08, 1.7975961452430687e-08, 1.7975961452430687e-08, 1.6594005037997429e-06, 1.6594005037997429e-06, 1.6594005037997429e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [3.729017970010661e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [74.07734813169982, 74.07734813169982, 10.598649194306251]
