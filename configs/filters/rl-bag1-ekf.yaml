# robot_localization's bag regression test_ekf_localization_node_bag1.test (noetic-devel
# 7bebbed, BSD-3-Clause) as a navtune filter: the node's parameters for test1.bag (Clearpath Husky outdoors, Microstrain 3DM-GX2 IMU mounted rotated),
# unchanged; the launch file's static_transform_publisher as static_transforms. Run on the
# log `navtune import` makes of the bag with configs/recordings/test1.yaml.
frequency: 30
sensor_timeout: 0.1
two_d_mode: false
map_frame: map
odom_frame: odom
base_link_frame: base_link
world_frame: odom
process_noise_covariance: [0.05, 0.05, 0.06, 0.03, 0.03, 0.06, 0.025, 0.025, 0.04, 0.01, 0.01, 0.02, 0.01, 0.01, 0.015]
initial_estimate_covariance: [1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9]
# static_transform_publisher 0 -0.3 0.52 -1.570796327 0 1.570796327 base_link imu_link (x y z yaw pitch roll)
static_transforms:
  - {parent: base_link, child: imu_link, translation: [0, -0.3, 0.52], rpy: [1.570796327, 0, -1.570796327]}

odom0: odom
odom0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
odom0_differential: false
odom0_relative: false
odom0_queue_size: 10

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, false, true, true, true]
imu0_differential: false
imu0_relative: false
imu0_remove_gravitational_acceleration: true
imu0_queue_size: 10
