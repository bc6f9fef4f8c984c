# robot_localization ekf_localization_node parameters exported by navtune 0.1.0 from tuning/tuned/paper-imu-usbl-consistent/tuned.yaml.
# The sensor names stand for the topics; remap them to yours.
ekf_filter_node:
  ros__parameters:
    frequency: 20
    sensor_timeout: 0.05
    two_d_mode: false
    dynamic_process_noise_covariance: false
    gravitational_acceleration: 9.8
    process_noise_covariance: [1.0000017795525948e-08, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.0200480765763183e-08, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.003231590105505414, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.19838998597426752, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.1963744371449837, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.2587156113256189, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 9.999998264449941e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.18628286928727725, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.04124459638514209, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.13083900185840056, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.14306007624107628, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.21803515373695972, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.29306567210692797, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.07016629375277984, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.044356592456832294]
    initial_estimate_covariance: [1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09]

    imu0: imu
    imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
    imu0_remove_gravitational_acceleration: true
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'imu' data).
    imu0_covariance_source: variances
    imu0_variances: [1.000000027540971e-07, 1.000000027540971e-07, 1.000000027540971e-07, 1.1371379744427566e-07, 1.1371379744427566e-07, 1.1371379744427566e-07, 1.6000004063346347e-08, 1.6000004063346347e-08, 1.6000004063346347e-08]

    pose0: depth
    pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'depth' data).
    pose0_covariance_source: variances
    pose0_variances: [0.20487334324137108]

    pose1: usbl
    pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'usbl' data).
    pose1_covariance_source: variances
    pose1_variances: [5.020358319741427, 5.020358319741427, 0.25]
