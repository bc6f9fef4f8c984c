# navtune filter configuration tuned by study 'paper-imu' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999998742146873, 0.0009999998742146873, 9.999999999999982e-09, 99.99995177379576, 99.99812556019101, 0.4524450218897531, 1.000005484941264e-08, 100.00000000000004, 9.999999999999982e-09, 0.13370193356701018, 0.13370193470189562, 0.13370205952810754, 99.99997831191605, 99.99984882442546, 0.0009762247779589205]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0000000000000002e-07, 1.0000000000000002e-07, 1.0000000000000002e-07, 1.4874617533586521e-07, 1.4874617533586521e-07, 1.4874617533586521e-07, 0.0006346443032232269, 0.0006346443032232269, 0.0006346443032232269]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]
