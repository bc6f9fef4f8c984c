# navtune filter configuration tuned by study 'paper-imu-dvl-consistent' (navtune 0.1.0)
tuned_on: {study: "paper-imu-dvl-consistent", scenario: "paper", preset: "as-run"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [3.5585687855705414e-08, 0.0011802672124187708, 4.548903836062996e-07, 0.0017991811415737561, 0.0020757608129927207, 1.0182442644833433e-08, 1.0500200955384598e-08, 4.03815533631622, 9.015161889884669e-06, 0.00106553300451208, 0.0004496096323280804, 8.02635368529389e-06, 5.757248488217444e-06, 15.335004658787598, 0.0011234899289223742]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [3.673719104147615e-05, 3.673719104147615e-05, 3.673719104147615e-05, 5.207844255434536e-09, 5.207844255434536e-09, 5.207844255434536e-09, 1.0313347151200277e-07, 1.0313347151200277e-07, 1.0313347151200277e-07]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [5.502641201298003]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [16.58794623072506, 16.58794623072506, 16.58794623072506]
