# navtune filter configuration tuned by study 'paper-imu-usbl-surface-longest' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.626384739820205, 2.182228689915194e-06, 0.0001286643731302297, 99.49847825326206, 1.645112765666467e-06, 0.1188967936373209, 6.304570973857804e-06, 2.691571288714499, 1.874017391061601e-07, 0.0010589712721392741, 0.0010589733511549597, 0.0010317244131551628, 0.009239043341410597, 1.0008550040939598e-08, 0.0018109377634732016]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.00020183650319080578, 0.00020183650319080578, 0.00020183650319080578, 4.82961771089996e-07, 4.82961771089996e-07, 4.82961771089996e-07, 0.16000000000000014, 0.16000000000000014, 0.16000000000000014]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.359109837810828e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2499.994491879533, 2499.994491879533, 0.25]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [4.958229314572304, 4.958229314572304]
