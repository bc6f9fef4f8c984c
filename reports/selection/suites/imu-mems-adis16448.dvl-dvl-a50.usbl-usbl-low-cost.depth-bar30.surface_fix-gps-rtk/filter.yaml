# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [9.999999999999982e-09, 7.231510924447864e-05, 0.00017334680822790315, 0.17018540934241894, 0.08010816605732088, 0.1167947556253903, 0.5983549934307123, 99.99998275034045, 0.1665781004358506, 0.22186050558434003, 0.22186179565413897, 0.22184962905376002, 0.20798358477473247, 0.22013010660939766, 0.2218292793251042]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0029046437016697975, 0.0029046437016697975, 0.0029046437016697975, 1.2655275843640824e-07, 1.2655275843640824e-07, 1.2655275843640824e-07, 1.8911151985653015e-05, 1.8911151985653015e-05, 1.8911151985653015e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.12516257311365567]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [8.716668037074944e-06, 8.716668037074944e-06, 8.716668037074944e-06]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [113.67369565516987, 113.67369565516987, 4.897310268497134]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [0.0017581000807999144, 0.0017581000807999144]
