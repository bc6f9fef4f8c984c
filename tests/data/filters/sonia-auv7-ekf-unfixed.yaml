# NOT A WORKING CONFIGURATION: configs/filters/sonia-auv7-ekf.yaml as it was before the pre-flight
# checks (navtune check), kept as the test fixture they must catch. The IMU is mounted without a
# rotation, but its frame is z-down (the accelerometer reads -9.8 m/s^2 on z at rest), so with
# gravity removed the filter fuses about -19.6 m/s^2 of vertical acceleration; the DVL's frame is
# z-down too. See the committed configuration for the fix.
# SONIA's AUV7 (tests/data/recordings/x15_*.bag, y10_*.bag, imported with
# configs/recordings/sonia-auv7.yaml) in robot_localization's ekf_localization_node: IMU
# orientation, rates and accelerations, the DVL's bottom-track velocity and the pressure depth.
# Not SONIA's own filter: robot_localization's default Q and a 30 Hz node, as a starting point
# that tuning/studies/sonia-auv7-likelihood.yaml tunes.
frequency: 30
sensor_timeout: 0.1
two_d_mode: false
map_frame: map
odom_frame: odom
base_link_frame: base_link
world_frame: odom
process_noise_covariance: [0.05, 0.05, 0.06, 0.03, 0.03, 0.06, 0.025, 0.025, 0.04, 0.01, 0.01, 0.02, 0.01, 0.01, 0.015]
initial_estimate_covariance: [1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9]
# The bags have no /tf_static. provider_dvl stamps both the twist and the pressure in frame /ENU:
# the twist is taken as the instrument's axes, aligned with base_link, and the depth as a world
# z, so /ENU is given as the root that odom and base_link both coincide with (these static
# transforms serve only the sensors' frames; the filter's own odom -> base_link is its state).
# The IMU (frame imu) is taken as mounted at base_link, axes aligned.
# In a ROS launch these frames need care: base_link must not get a static parent (the node
# publishes odom -> base_link), so give the DVL's messages a frame of their own there. Nor does
# robot_localization subscribe to TwistStamped or FluidPressure: its twist0 and pose0 want
# TwistWithCovarianceStamped (the mapping's variances) and PoseWithCovarianceStamped (the depth
# as z), which a small relay node must publish; the exported ekf.yaml names the recorded topics.
static_transforms:
  - {parent: /ENU, child: odom, translation: [0, 0, 0], rpy: [0, 0, 0]}
  - {parent: /ENU, child: base_link, translation: [0, 0, 0], rpy: [0, 0, 0]}
  - {parent: base_link, child: imu, translation: [0, 0, 0], rpy: [0, 0, 0]}

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_differential: false
imu0_relative: false
imu0_remove_gravitational_acceleration: true

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
