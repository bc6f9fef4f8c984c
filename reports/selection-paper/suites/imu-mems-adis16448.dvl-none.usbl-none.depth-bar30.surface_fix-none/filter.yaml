# navtune filter configuration tuned by study 'paper: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0010000000073544667, 0.0010000000073544667, 1.0464923286303074e-08, 18.34406975067415, 100.00000443086523, 0.6822070984787078, 95.68309432315854, 99.37635806597248, 0.21643415850068318, 0.6343092426173799, 0.634309436823166, 0.6343095725786907, 7.947140700891217, 0.5195328813780048, 0.4304433136913275]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0023875440355736e-07, 1.0023875440355736e-07, 1.0023875440355736e-07, 9.172775455257728e-08, 9.172775455257728e-08, 9.172775455257728e-08, 2.3246063009996134e-06, 2.3246063009996134e-06, 2.3246063009996134e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.08706094526115538]
