# navtune filter configuration tuned by study 'paper-imu-usbl-surface-5s' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.1469125887832437e-08, 8.887549900045258e-06, 0.0010018286145812788, 0.21953336716602878, 0.20340893201066998, 0.0053845733147026625, 3.869658575965611e-08, 0.012484085407383902, 0.021661482223373472, 0.20476734308197744, 0.20476734308197686, 0.2047662597443114, 0.7191726454757127, 9.999999999999982e-09, 0.3040513201349702]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.00032420735535337663, 0.00032420735535337663, 0.00032420735535337663, 1.299792059451852e-07, 1.299792059451852e-07, 1.299792059451852e-07, 0.15999999484269772, 0.15999999484269772, 0.15999999484269772]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.014555833974406527]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2499.9998613227276, 2499.9998613227276, 0.25]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [6.1035005093560555, 6.1035005093560555]
