# The sensor-suite selection's filter template (configs/selection/*.yaml): one input for every
# sensor a catalog suite can carry, read from the log's default sensor names. A suite's filter
# keeps the inputs whose sensor it has (an IMU-and-depth suite keeps imu0 and pose0 only).
# robot_localization ekf_localization_node parameters plus navtune's covariance keys, as
# paper-imu-dvl-usbl.yaml and paper-imu-usbl-surface.yaml: 20 Hz, the paper's Q (equation 12),
# R from the sensors' reported covariances (each suite's catalog values), tuned per suite.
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

pose2: surface_fix
pose2_config: [true,  true,  false,
               false, false, false,
               false, false, false,
               false, false, false,
               false, false, false]
pose2_covariance_source: reported_std
