# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999952913091, 0.0009999999952913091, 0.003948035399726519, 0.08444310945633986, 6.864701883808839e-05, 0.00012143577101909348, 0.00011464785230208526, 0.0005492294070716493, 58.2193748831067, 0.18469881104554134, 0.3017838045234483, 0.1843373247564109, 4.250801572119751, 32.257724863290605, 0.195948418710516]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.00153377780181238, 0.00153377780181238, 0.00153377780181238, 1.3449082601341514e-07, 1.3449082601341514e-07, 1.3449082601341514e-07, 0.0010559115018016687, 0.0010559115018016687, 0.0010559115018016687]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [1.2260244458258527]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [1.5055137483474855e-05, 1.5055137483474855e-05, 1.5055137483474855e-05]
