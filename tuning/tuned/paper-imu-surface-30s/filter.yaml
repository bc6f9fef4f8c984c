# navtune filter configuration tuned by study 'paper-imu-surface-30s' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.3913501410040765, 0.0005320683948755629, 0.0001600580693521621, 0.29593104799909514, 0.27134543478725615, 0.2704812714284981, 8.029872262291197e-07, 100.00000000000004, 0.0040956149965205805, 0.2738542715843298, 0.273854271584325, 0.2738542708802264, 0.27048680653150553, 0.273890261820256, 0.2738562738401166]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [9.691930326307623e-05, 9.691930326307623e-05, 9.691930326307623e-05, 1.1851260078231087e-07, 1.1851260078231087e-07, 1.1851260078231087e-07, 3.415059612608064e-06, 3.415059612608064e-06, 3.415059612608064e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]

pose1: surface_fix
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [0.02373334739164188, 0.02373334739164188]
