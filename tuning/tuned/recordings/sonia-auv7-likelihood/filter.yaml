# navtune filter configuration tuned by study 'sonia-auv7-likelihood' (navtune 0.1.0)
tuned_on: {study: "sonia-auv7-likelihood", scenario: "SONIA AUV7 pool run", recordings: ["../../tests/data/recordings/y10_2017-11-18-22-52-01.bag"]}
frequency: 30
sensor_timeout: 0.1
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: -9.80665
process_noise_covariance: [0.03560503973172267, 0.03560503973172267, 0.0996135019897311, 1.9017581378647648e-06, 3.272931231042253e-06, 0.04158972694145786, 0.0005076328550635037, 0.00033044687405310016, 9.541367802921592e-05, 0.004139351306190706, 0.0061369550264603724, 0.004309040205330352, 0.006169845327910736, 0.002165253172948317, 0.060747205531162835]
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
