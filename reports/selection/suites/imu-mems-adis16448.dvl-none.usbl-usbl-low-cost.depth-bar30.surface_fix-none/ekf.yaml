# robot_localization ekf_localization_node parameters exported by navtune 0.1.0 from reports/selection/suites/imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none/tuned.yaml.
# The sensor names stand for the topics; remap them to yours.
ekf_filter_node:
  ros__parameters:
    frequency: 20
    sensor_timeout: 0.05
    two_d_mode: false
    dynamic_process_noise_covariance: false
    gravitational_acceleration: 9.8
    process_noise_covariance: [0.16271337387899693, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 8.43369391662035e-08, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.000002100912332e-08, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.002723757211761221, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.4371831732201163, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.0005266877521840406, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.0291969899178948, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.4727728396499386, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.06026535027068132, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.002488075687420021, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.0024880769168560365, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.0024880740151304453, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4.742953880473066e-05, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4.5598812031813394e-06, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.00317493783310763]
    initial_estimate_covariance: [1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09]

    imu0: imu
    imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
    imu0_remove_gravitational_acceleration: true
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'imu' data).
    imu0_covariance_source: variances
    imu0_variances: [0.022695065261540505, 0.022695065261540505, 0.022695065261540505, 5.035021849285156e-07, 5.035021849285156e-07, 5.035021849285156e-07, 0.1598511852138593, 0.1598511852138593, 0.1598511852138593]

    pose0: depth
    pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'depth' data).
    pose0_covariance_source: variances
    pose0_variances: [0.0028529652828957457]

    pose1: usbl
    pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'usbl' data).
    pose1_covariance_source: variances
    pose1_variances: [0.9021317900898057, 0.9021317900898057, 0.25]
