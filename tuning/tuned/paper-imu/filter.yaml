# navtune filter configuration tuned by study 'paper-imu' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999850257642, 0.0009999999850257642, 9.999999999999982e-09, 50.461852400324865, 0.4614304586443432, 0.12504519225118907, 7.211624302356587e-07, 100.00000000000004, 1.0000020007655618e-08, 0.12502218656607558, 0.12502218646561256, 0.12502219398597203, 7.30391271679826, 9.83964616375704, 0.0009771222951553257]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0000000000000002e-07, 1.0000000000000002e-07, 1.0000000000000002e-07, 1.5185503561020026e-07, 1.5185503561020026e-07, 1.5185503561020026e-07, 0.0006350438593105094, 0.0006350438593105094, 0.0006350438593105094]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]
