# navtune filter configuration tuned by study 'paper-imu-dvl' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0010000000000000002, 0.0010000000000000002, 9.999999999999982e-09, 0.3, 0.12210222848756432, 0.3, 9.999999999999982e-09, 6.059061286807697, 3.821416260383357e-05, 0.3, 0.3, 0.3, 3.5574673039856874e-05, 0.3, 0.3]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [8.185501310156978e-06, 8.185501310156978e-06, 8.185501310156978e-06, 1.1519236000000001e-07, 1.1519236000000001e-07, 1.1519236000000001e-07, 6.361080280343779e-07, 6.361080280343779e-07, 6.361080280343779e-07]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [25.00000000000003, 25.00000000000003, 25.00000000000003]
