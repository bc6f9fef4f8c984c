# navtune filter configuration tuned by study 'paper: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [3.049549808504282e-06, 1.935642536737733e-07, 8.887001972675771e-06, 0.6648309549384793, 0.49217843391663996, 1.3659070768604873e-05, 8.236696936493166, 21.545213187576532, 40.93195461343925, 0.23825448637940333, 0.2380982913538778, 0.23836074505487356, 0.27223383530996037, 0.20896623548460594, 0.23856173853102636]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0971135474719632, 0.0971135474719632, 0.0971135474719632, 1.2347353363750139e-07, 1.2347353363750139e-07, 1.2347353363750139e-07, 1.708684234890482e-05, 1.708684234890482e-05, 1.708684234890482e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [1.979890743108909e-06]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [2.2246846838683948e-05, 2.2246846838683948e-05, 2.2246846838683948e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [473.0694889249137, 473.0694889249137, 10.598649194306251]
