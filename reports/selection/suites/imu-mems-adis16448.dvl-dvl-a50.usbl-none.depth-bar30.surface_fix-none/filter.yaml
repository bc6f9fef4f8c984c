# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999952913091, 0.0009999999952913091, 0.003968066099442399, 0.08476746291322028, 6.971281092428569e-05, 0.00011094016875286249, 0.00011357776875548994, 0.0005943739799547237, 61.44675402307331, 0.18469869821794963, 0.30186813862147027, 0.1842908479258392, 4.172533656825537, 34.85639140978338, 0.19600884893386689]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0016468433914219138, 0.0016468433914219138, 0.0016468433914219138, 1.344906451993494e-07, 1.344906451993494e-07, 1.344906451993494e-07, 0.00104831976317205, 0.00104831976317205, 0.00104831976317205]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [1.155704115938555]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [1.3332094972857255e-05, 1.3332094972857255e-05, 1.3332094972857255e-05]
