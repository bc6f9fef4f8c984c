# navtune filter configuration tuned by study 'paper-imu-usbl-surface-10s' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [6.519398066359251e-06, 1.4870748154696177e-06, 1.7189618818680277e-08, 1.0898111702604677e-07, 2.0445568755697818e-07, 5.4801804320701365e-08, 3.531280189090854e-08, 0.01298906828542771, 3.353168906327077e-07, 3.2120403047860326e-07, 3.1535743952191503e-07, 3.378187895281808e-06, 0.04386965826279332, 9.999999999999982e-09, 0.0004149383246292168]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0000000000000009, 1.0000000000000009, 1.0000000000000009, 6.577425927335682e-06, 6.577425927335682e-06, 6.577425927335682e-06, 0.16000000000000014, 0.16000000000000014, 0.16000000000000014]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2500.0000000000023, 2500.0000000000023, 0.25]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [4.634407034248801, 4.634407034248801]
