# navtune filter configuration tuned by study 'paper: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999950927453, 0.0009999999950927453, 0.007236592943824084, 0.0012517588338577443, 7.135659534003812e-06, 0.2321948620412176, 0.0009910190370588125, 81.06375559969642, 0.6782048120670818, 0.18058041346624948, 0.180602405568376, 0.18069580992908582, 0.213323251251177, 0.2061332543832009, 0.1757448340893338]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.06606148705269363, 0.06606148705269363, 0.06606148705269363, 1.3495090501501557e-07, 1.3495090501501557e-07, 1.3495090501501557e-07, 1.36950385119566e-05, 1.36950385119566e-05, 1.36950385119566e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.013387506712013181]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [1.0502187519145631e-07, 1.0502187519145631e-07, 1.0502187519145631e-07]
