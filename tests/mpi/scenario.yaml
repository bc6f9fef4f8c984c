# A 20 m line at 5 m depth (40 s): short enough for a test, long for the IMU alone to drift.
name: line
mission:
  waypoints: [[0, 0], [20, 0]]
  depth: 5
  speed: 0.5
  seabed_depth: 20
sensors:
  imu: {}
  dvl: {noise_sigma: 0.02}
  depth: {}
