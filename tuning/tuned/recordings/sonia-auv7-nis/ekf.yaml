# robot_localization ekf_localization_node parameters exported by navtune 0.1.0 from tuning/tuned/recordings/sonia-auv7-nis/tuned.yaml.
# The inputs name the recording's topics.
ekf_filter_node:
  ros__parameters:
    frequency: 30
    sensor_timeout: 0.1
    two_d_mode: false
    dynamic_process_noise_covariance: false
    gravitational_acceleration: -9.80665
    process_noise_covariance: [0.037012120296170875, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.037012120296170875, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.09961241617590746, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3.761228480906131e-05, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3.80931706690232e-05, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.043341108544822274, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.00033560342096981274, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.0002883789282623553, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4.0732939989163095e-05, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.004139327828426801, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.006136969707097137, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.004309020901790829, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.0000000000000004e-06, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.0000000000000004e-06, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.02363041197562987]
    initial_estimate_covariance: [1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1e-09]

    imu0: /provider_imu/imu
    imu0_config: [false, false, false, false, false, false, false, false, false, true, true, true, true, true, true]
    imu0_remove_gravitational_acceleration: true
    # navtune: R is each message's covariance, as robot_localization takes it.

    twist0: /provider_dvl/dvl_twist
    twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
    # navtune: R is each message's covariance, as robot_localization takes it.

    pose0: /provider_dvl/dvl_pressure
    pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
    # navtune: R is each message's covariance, as robot_localization takes it.

    # navtune: the static transforms this filter assumes; publish them, e.g.
    #   ros2 run tf2_ros static_transform_publisher 0 0 0 0 0 0 1 /ENU odom
    #   ros2 run tf2_ros static_transform_publisher 0 0 0 1 0 0 6.123233995736766e-17 /ENU base_link
    #   ros2 run tf2_ros static_transform_publisher 0 0 0 1 0 0 6.123233995736766e-17 base_link imu
