# navtune filter configuration tuned by study 'paper-imu-surface-30s' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.3268679711217941, 0.024977663843160004, 1.0001005156281238e-08, 2.4237951396652684, 3.705099890273827e-07, 0.3, 3.392116437521278e-08, 99.99911606798584, 7.319946841419655e-05, 0.3, 0.3, 0.3, 0.0004135419119670551, 0.3, 0.00011200034643063702]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.197738194491167e-07, 1.197738194491167e-07, 1.197738194491167e-07, 1.1519236000000001e-07, 1.1519236000000001e-07, 1.1519236000000001e-07, 1.3120067561898584e-05, 1.3120067561898584e-05, 1.3120067561898584e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358988267464063e-05]

pose1: surface_fix
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [0.0025000000000000005, 0.0025000000000000005]
