# navtune filter configuration tuned by study 'paper-imu-dvl' (navtune 0.1.0)
tuned_on: {study: "paper-imu-dvl", scenario: "paper", preset: "as-run"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0010038825656459311, 0.0023523430306732146, 1.0000251473753148e-08, 0.11813741753056108, 0.11417779784128362, 1.2652121533066423, 1.000002629357679e-08, 6.060997877108177, 3.7549103654036264e-05, 0.45730594020068105, 0.47050948347132826, 0.45404405810105947, 4.926560097032228e-05, 0.25026370885358307, 0.004505234171385243]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [5.556760234448199e-06, 5.556760234448199e-06, 5.556760234448199e-06, 2.530963184659226e-07, 2.530963184659226e-07, 2.530963184659226e-07, 8.757105302605642e-07, 8.757105302605642e-07, 8.757105302605642e-07]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [25.00000000000003, 25.00000000000003, 25.00000000000003]
