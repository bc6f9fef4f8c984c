# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.004550468595391013, 0.06856856500165358, 1.2600501111938594e-05, 0.3506083987885883, 0.026899444371464267, 0.02317463918289936, 0.09776565136936764, 0.844147038645725, 4.778723939857345, 0.2884772141008376, 0.2884786513305089, 0.2884760045655535, 0.26369811919161806, 0.28933766871883704, 0.2884979178798669]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.016264441234075073, 0.016264441234075073, 0.016264441234075073, 1.1658562504061545e-07, 1.1658562504061545e-07, 1.1658562504061545e-07, 1.766983205017424e-05, 1.766983205017424e-05, 1.766983205017424e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.002460248565322521]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [1.0000133904264746e-07, 1.0000133904264746e-07, 1.0000133904264746e-07]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [4.951919588118017, 4.951919588118017, 1.2551104827983472]
