# navtune filter configuration tuned by study 'sonia-auv7-nis' (navtune 0.1.0)
tuned_on: {study: "sonia-auv7-nis", scenario: "SONIA AUV7 pool run", recordings: ["../../tests/data/recordings/y10_2017-11-18-22-52-01.bag"]}
frequency: 30
sensor_timeout: 0.1
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: -9.80665
process_noise_covariance: [0.037012120296170875, 0.037012120296170875, 0.09961241617590746, 3.761228480906131e-05, 3.80931706690232e-05, 0.043341108544822274, 0.00033560342096981274, 0.0002883789282623553, 4.0732939989163095e-05, 0.004139327828426801, 0.006136969707097137, 0.004309020901790829, 1.0000000000000004e-06, 1.0000000000000004e-06, 0.02363041197562987]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, false, false, false, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]

static_transforms:
  - {parent: /ENU, child: odom, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}
  - {parent: /ENU, child: base_link, translation: [0, 0, 0], rotation: [1, 0, 0, 6.123233995736766e-17]}
  - {parent: base_link, child: imu, translation: [0, 0, 0], rotation: [1, 0, 0, 6.123233995736766e-17]}
