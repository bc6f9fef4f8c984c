# navtune filter configuration tuned by study 'paper-imu-usbl-surface-longest' (navtune 0.1.0)
tuned_on: {study: "paper-imu-usbl-surface-longest", scenario: "paper-surface", preset: "as-run"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.8548796371302445e-08, 2.1786551233356092e-08, 2.387222201700028e-07, 1.738233081879852e-05, 3.215940026578334e-07, 0.00041315366671459405, 1.0716426606004693e-08, 0.01418790910839574, 2.0831827280996015e-07, 1.8670002867966242e-06, 1.821836438119609e-06, 1.5975412790733044e-08, 99.37195664170302, 9.999999999999982e-09, 17.318327725167727]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0006512859226752652, 0.0006512859226752652, 0.0006512859226752652, 9.805211660389326e-06, 9.805211660389326e-06, 9.805211660389326e-06, 0.16000000000000014, 0.16000000000000014, 0.16000000000000014]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.00018553114461501854]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2500.0000000000023, 2500.0000000000023, 0.25]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [3.0620488150899327e-06, 3.0620488150899327e-06]
