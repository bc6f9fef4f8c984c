# navtune filter configuration tuned by study 'sonia-auv7-likelihood' (navtune 0.1.0)
frequency: 30
sensor_timeout: 0.1
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.80665
process_noise_covariance: [0.047735169091085036, 0.047735169091085036, 0.12481190198483297, 1.1542284327936687e-06, 9.610908366165111e-06, 5.2832992073101185e-05, 0.7012653036938281, 0.2192426107175963, 10.000000000000002, 0.0042625848507031475, 0.006487882897723603, 0.004272203209004721, 0.20121236097447553, 0.13828468429087853, 10.000000000000002]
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
