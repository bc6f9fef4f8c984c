# navtune filter configuration tuned by study 'paper-imu-usbl-surface-longest' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [5.458970000653669e-08, 1.4804237605903844e-08, 1.0928546266476918e-08, 0.7555340771461683, 0.06583705217872132, 0.07116175577055484, 9.999999999999982e-09, 20.354909041276105, 2.8984966476247874e-05, 0.04675131373304424, 0.046752372431896005, 0.04675028333020022, 0.001432355879264615, 0.04652434872032202, 0.04638236168627178]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [2.069109606729415e-05, 2.069109606729415e-05, 2.069109606729415e-05, 2.037257585195863e-07, 2.037257585195863e-07, 2.037257585195863e-07, 3.697940284151495e-08, 3.697940284151495e-08, 3.697940284151495e-08]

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
pose2_variances: [1.884982377066446, 1.884982377066446]
