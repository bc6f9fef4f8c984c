# navtune filter configuration tuned by study 'paper-imu-usbl' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [5.224286841539145e-08, 1.2429228088695088e-07, 3.0221484267423035e-05, 0.1409126482161254, 5.573097576895527e-07, 0.19971569259685779, 1.0003542256722153e-08, 91.85897036585605, 3.289399205025949e-07, 0.1329440944362288, 0.13294392975580974, 0.13294403344175823, 0.2439749856292936, 0.132167654004051, 0.13094347721715038]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0167556952953696e-07, 1.0167556952953696e-07, 1.0167556952953696e-07, 1.5480062074370576e-07, 1.5480062074370576e-07, 1.5480062074370576e-07, 1.6006130932222528e-08, 1.6006130932222528e-08, 1.6006130932222528e-08]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358943651481422e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2499.9900919071592, 2499.9900919071592, 0.25]
