# robot_localization ekf_localization_node parameters exported by navtune 0.1.0 from tuning/tuned/paper-imu-dvl-usbl-calibrated/tuned.yaml.
# The sensor names stand for the topics; remap them to yours.
ekf_filter_node:
  ros__parameters:
    frequency: 20
    sensor_timeout: 0.05
    two_d_mode: false
    dynamic_process_noise_covariance: false
    gravitational_acceleration: 9.8
    process_noise_covariance: [1.0000009578713384e-08, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.0028685965349951213, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2.45634064263234e-07, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.005587765879055485, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.0029012834633363052, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.005814638474984483, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 9.99999819186915e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.04236355094424142, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.015435322191148525, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.005163115197531429, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.00527983710841401, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.005834547577800647, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.6178756814096444e-06, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.004372320727575563, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.004179510602166027]
    initial_estimate_covariance: [1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09]

    imu0: imu
    imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
    imu0_remove_gravitational_acceleration: true
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'imu' data).
    imu0_covariance_source: variances
    imu0_variances: [9.999999851292006e-08, 9.999999851292006e-08, 9.999999851292006e-08, 3.268480405198262e-07, 3.268480405198262e-07, 3.268480405198262e-07, 1.6000000731490296e-08, 1.6000000731490296e-08, 1.6000000731490296e-08]

    pose0: depth
    pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'depth' data).
    pose0_covariance_source: variances
    pose0_variances: [935.8905484754708]

    twist0: dvl
    twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'dvl' data).
    twist0_covariance_source: variances
    twist0_variances: [0.006655942878885672, 0.006655942878885672, 0.006655942878885672]

    pose1: usbl
    pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
    # navtune: robot_localization takes R from each message's covariance; have the sensor
    # driver publish these variances (one per column of the 'usbl' data).
    pose1_covariance_source: variances
    pose1_variances: [13.933768849379426, 13.933768849379426, 0.25]
