# navtune filter configuration tuned by study 'paper-imu-dvl' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999811395556, 0.0009999999811395556, 1.3590373787147555e-08, 3.7862245288289507, 1.7481668957783598e-07, 0.149580117515002, 1.02639577513589e-08, 6.043444557770067, 3.6284057925227196e-05, 0.0011987578362533298, 8.087261543865253e-07, 0.0364646351129938, 1.5683407136950417e-05, 95.26776896595328, 0.016753159960723078]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [5.564403611543264e-07, 5.564403611543264e-07, 5.564403611543264e-07, 2.102393123917955e-07, 2.102393123917955e-07, 2.102393123917955e-07, 2.7976922120014394e-07, 2.7976922120014394e-07, 2.7976922120014394e-07]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.359913149332118e-05]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [24.997374723489123, 24.997374723489123, 24.997374723489123]
