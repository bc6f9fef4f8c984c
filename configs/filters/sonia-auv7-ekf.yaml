# SONIA's AUV7 (tests/data/recordings/x15_*.bag, y10_*.bag, imported with
# configs/recordings/sonia-auv7.yaml) in robot_localization's ekf_localization_node: the IMU's rates
# and accelerations, the DVL's bottom-track velocity and the pressure depth. Not SONIA's own
# filter: robot_localization's default Q and a 30 Hz node, as a starting point that
# tuning/studies/sonia-auv7-likelihood.yaml tunes.
#
# The vehicle's sensors are all z-down (FRD body, NED world), which robot_localization does not
# assume (REP-103/145: FLU body, ENU world). `navtune check` on the bags (docs/recordings.md,
# "Pre-flight checks") and the data show it:
# - IMU, accelerometer: at rest it reads (-0.18, 0.10, -9.81) m/s^2 (y10) and (-0.18, -0.01, -9.78)
#   (x15) in frame imu: z points down. Hence the roll of pi on base_link -> imu below (FRD -> FLU);
#   its rates then come out FLU as well (the gyro turns with the orientation, slope +1 per axis).
# - IMU, orientation: level at rest (roll, pitch ~0.01 rad) while its z axis points down: the
#   quaternion is the FRD frame relative to a z-down (NED) world. No static transform converts that
#   (psi_ENU = pi/2 - psi_NED, pitch changes sign): after the roll of pi the node would take
#   base_link to be upside down (roll pi against gravity's 0). So the orientation is not fused;
#   attitude is integrated from the gyro. Converting the quaternion to ENU upstream (the relay node
#   the DVL needs anyway, below) would let it be fused.
# - IMU, gravity: robot_localization removes g R(q)^T z with the message's own orientation q, in
#   the IMU's frame, before the mount. With q relative to NED, whose z points down, the specific
#   force of gravity there is -g z: gravitational_acceleration: -9.80665 removes it exactly (what
#   the filter fuses at rest: (0.02, 0.00, 0.00) m/s^2 on y10). With +9.80665 it fused 2g (-19.6
#   m/s^2 unrotated, +19.6 with the roll of pi), the error tuning had widened Q.vz and Q.az for.
# - DVL: its vertical velocity is the negative of the depth's rate (slope -0.97, r = -0.995 on y10,
#   where it dives to 2.3 m) and its axes follow the IMU's (its velocity changes against the IMU's
#   gravity-free acceleration: slope +0.97 on z): the DVL is FRD like the IMU, so its frame
#   (/ENU, as provider_dvl stamps it) gets the same roll of pi relative to base_link.
# - Depth: z is world up already (the mapping converts the gauge pressure, negative below the
#   surface), so odom coincides with /ENU; provider_dvl's "/ENU" frame name is not ENU for the twist.
frequency: 30
sensor_timeout: 0.1
two_d_mode: false
gravitational_acceleration: -9.80665
map_frame: map
odom_frame: odom
base_link_frame: base_link
world_frame: odom
process_noise_covariance: [0.05, 0.05, 0.06, 0.03, 0.03, 0.06, 0.025, 0.025, 0.04, 0.01, 0.01, 0.02, 0.01, 0.01, 0.015]
initial_estimate_covariance: [1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9]
# The bags have no /tf_static. provider_dvl stamps both the twist and the pressure in frame /ENU:
# /ENU is given as the root that odom coincides with (the depth's world frame) and that base_link
# is rolled by pi from (the twist's FRD axes); these static transforms serve only the sensors'
# frames (the filter's own odom -> base_link is its state).
# In a ROS launch these frames need care: base_link must not get a static parent (the node
# publishes odom -> base_link), so give the DVL's messages a frame of their own there (dvl, with
# base_link -> dvl rpy [pi, 0, 0]). Nor does robot_localization subscribe to TwistStamped or
# FluidPressure: its twist0 and pose0 want TwistWithCovarianceStamped (the mapping's variances)
# and PoseWithCovarianceStamped (the depth as z), which a small relay node must publish; the
# exported ekf.yaml names the recorded topics.
static_transforms:
  - {parent: /ENU, child: odom, translation: [0, 0, 0], rpy: [0, 0, 0]}
  - {parent: /ENU, child: base_link, translation: [0, 0, 0], rpy: [3.141592653589793, 0, 0]}
  - {parent: base_link, child: imu, translation: [0, 0, 0], rpy: [3.141592653589793, 0, 0]}

imu0: imu
imu0_config: [false, false, false, false, false, false, false, false, false, true, true, true, true, true, true]
imu0_differential: false
imu0_relative: false
imu0_remove_gravitational_acceleration: true

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
