# navtune filter configuration tuned by study 'rl-test1-gps' (navtune 0.1.0)
tuned_on: {study: "rl-test1-gps", scenario: "robot_localization test1.bag (Husky outdoors)", recordings: ["../../tests/data/recordings/test1.bag"]}
frequency: 30
sensor_timeout: 0.1
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.80665
process_noise_covariance: [0.08533728294533865, 0.022306255090854307, 0.008906279355888048, 3.0001029917312394, 0.00014851882872586177, 0.5793632567462024, 1.0000000000000004e-06, 1.0000000000000004e-06, 0.0022053384100382926, 0.0009478194808498582, 0.11454395964552357, 0.050819290085918, 1.0000000000000004e-06, 10.000000000000002, 0.00022061075421158377]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

odom0: odom
odom0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
odom0_queue_size: 10

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, false, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_queue_size: 10

static_transforms:
  - {parent: base_link, child: imu_link, translation: [0, -0.3, 0.52], rotation: [0.5, -0.5000000001025517, -0.5, 0.4999999998974482]}
