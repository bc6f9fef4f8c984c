# robot_localization's bag regression test_ukf_localization_node_bag2.test (noetic-devel
# 7bebbed, BSD-3-Clause) as a navtune filter: the node's parameters for test2.bag (Jackal in Gazebo),
# unchanged; the launch file's static_transform_publisher as static_transforms. Run on the
# log `navtune import` makes of the bag with configs/recordings/test2.yaml.
node: ukf_localization_node
alpha: 0.001
kappa: 0
beta: 2
frequency: 50
sensor_timeout: 0.1
two_d_mode: false
map_frame: map
odom_frame: odom
base_link_frame: base_link
world_frame: odom
process_noise_covariance: [0.03, 0.03, 0.4, 0.03, 0.03, 0.06, 0.025, 0.025, 0.05, 0.002, 0.002, 0.004, 0.01, 0.01, 0.01]
initial_estimate_covariance: [1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9]

odom0: odom
odom0_config: [false, false, false, false, false, false, true, true, true, false, false, true, false, false, false]
odom0_queue_size: 10

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_queue_size: 10
