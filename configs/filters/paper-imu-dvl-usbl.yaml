# The paper's IMU+DVL+USBL configuration (Table II row 4).
# robot_localization ekf_localization_node parameters (this file drops into a launch as is,
# apart from the sensor names, which stand for the topics) plus navtune's covariance keys.
# The paper's filter: 20 Hz, its Q (equation 12), R from the sensors' reported covariances
# (the values configured in the simulator, Table I).
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8   # the simulated world's g (Gazebo's 9.8), not RL's 9.80665
process_noise_covariance: [1.0e-3, 1.0e-3, 1.0e-3, 0.3, 0.3, 0.3, 0.5, 0.5, 0.1, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3]
initial_estimate_covariance: [1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9, 1.0e-9]

imu0: imu
imu0_config: [false, false, false,
              true,  true,  true,
              false, false, false,
              true,  true,  true,
              true,  true,  true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: reported_std

pose0: depth
pose0_config: [false, false, true,
               false, false, false,
               false, false, false,
               false, false, false,
               false, false, false]
pose0_covariance_source: reported_std

twist0: dvl
twist0_config: [false, false, false,
                false, false, false,
                true,  true,  true,
                false, false, false,
                false, false, false]
twist0_covariance_source: reported_std

pose1: usbl
pose1_config: [true,  true,  false,
               false, false, false,
               false, false, false,
               false, false, false,
               false, false, false]
pose1_covariance_source: reported_std
