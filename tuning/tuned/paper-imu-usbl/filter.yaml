# navtune filter configuration tuned by study 'paper-imu-usbl' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.3754930721906301e-06, 5.9134042488635655e-06, 3.0218629531133434e-05, 0.014226250751673702, 0.16263012965188406, 0.1479682470882366, 1.000000853131393e-08, 91.86958701216291, 3.2771107546866957e-07, 0.1589940671388158, 0.1589940671386129, 0.1589941066792471, 0.17093915711038324, 0.15889792359042845, 0.15902408342695526]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0000000000000002e-07, 1.0000000000000002e-07, 1.0000000000000002e-07, 1.403579335461381e-07, 1.403579335461381e-07, 1.403579335461381e-07, 1.6000008838325667e-08, 1.6000008838325667e-08, 1.6000008838325667e-08]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2500.0000000000023, 2500.0000000000023, 0.25]
