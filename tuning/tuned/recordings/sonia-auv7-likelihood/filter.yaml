# navtune filter configuration tuned by study 'sonia-auv7-likelihood' (navtune 0.1.0)
frequency: 30
sensor_timeout: 0.1
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.80665
process_noise_covariance: [0.04773625167735978, 0.04773625167735978, 0.1256085421247529, 1.3238506691804405e-06, 1.0171970816238524e-05, 5.317953113457036e-05, 0.7084992515608947, 0.2172414792713744, 10.000000000000002, 0.004257568817998095, 0.006496026544862521, 0.004295748667531459, 0.20144070343503678, 0.13862634410520086, 10.000000000000002]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]

static_transforms:
  - {parent: /ENU, child: odom, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}
  - {parent: /ENU, child: base_link, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}
  - {parent: base_link, child: imu, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}
