# navtune filter configuration tuned by study 'paper: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.639037331932516e-05, 1.0003904041832941e-05, 0.000705509000149003, 4.130511947864484, 0.000686201312047518, 0.00017970550524770118, 0.01892767345321947, 0.00415611771930974, 0.3179441858909642, 0.005783608326257647, 0.005727015097298193, 0.005845420255682587, 0.003819599535628291, 0.007804700435172721, 0.005730055374036768]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.5151434740499147, 0.5151434740499147, 0.5151434740499147, 3.1404760912445264e-07, 3.1404760912445264e-07, 3.1404760912445264e-07, 4.577732984705285e-05, 4.577732984705285e-05, 4.577732984705285e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [1.6630374532890763e-06]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [3.77132248524332e-05, 3.77132248524332e-05, 3.77132248524332e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [0.6808566315299345, 0.6808566315299345, 2.6138810976562508]
