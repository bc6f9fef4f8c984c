# navtune filter configuration tuned by study 'paper-imu-usbl' (navtune 0.1.0)
tuned_on: {study: "paper-imu-usbl", scenario: "paper", preset: "as-run"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.6231496769528038e-05, 2.606497794170138e-05, 4.322273287246834e-06, 0.03185448686763024, 0.0023470105552864553, 2.2636296066088535e-08, 3.23455106814207e-08, 21.714376237976648, 4.232088818089551e-05, 0.00014028929259127422, 0.00014028259936773674, 1.2203584212419064e-08, 0.2303152687150228, 1.0608578065987033e-08, 0.08717458197151616]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.7945684770229187, 0.7945684770229187, 0.7945684770229187, 0.0003736834395101573, 0.0003736834395101573, 0.0003736834395101573, 1.1712758117472793e-05, 1.1712758117472793e-05, 1.1712758117472793e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.9956365618910973]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2310.124557723301, 2310.124557723301, 0.25]
