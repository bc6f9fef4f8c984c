# Litter search: a lawnmower survey over a 200 m x 150 m area of seabed, flown at 3 m altitude
# so that a downward camera or a forward-looking sonar sees the bottom, in 10 m lanes at 1 m/s
# for one hour (set mission.survey.duration from 1800 s to several hours; the lanes are flown
# back over the area once it is covered). No resurfacing: the vehicle navigates on its IMU, DVL,
# depth and a USBL on the support boat, whose accuracy grows with slant range.
name: litter-survey-1h
preset: as-intended
seed: 1
truth_rate: 10           # Hz: enough to score an hour-long estimate

mission:
  survey:
    area:
      rectangle: {origin: [0, 0], length: 200, width: 150, heading_deg: 0}
    lane_spacing: 10     # m: a camera footprint of about 4 m at 3 m altitude, sonar swaths wider
    lane_heading_deg: 0  # lanes along x (East)
    duration: 3600       # s of nominal path at mission.speed
  altitude: 3            # m above the seabed -> depth 27 m
  seabed_depth: 30
  start_at_surface: true
  descent_rate: 0.5
  speed: 1.0             # m/s
  max_acceleration: 0.1
  max_yaw_rate: 0.3      # rad/s: 3.3 m turn radius at 1 m/s, two turns fit a 10 m lane spacing
  max_yaw_acceleration: 0.2
  gravity: 9.8
  latitude: 45           # deg (only a gyrocompass's heading accuracy depends on it)

resurfacing:
  mode: none

sensors:
  imu:                   # Table I values; a magnetometer AHRS heading error (see docs/simulation.md)
    rate: 50
    heading_bias: 0.0175         # rad: 1 deg residual calibration bias
    heading_error_sigma: 0.0349  # rad: 2 deg RMS, a typical MEMS AHRS heading specification
    heading_error_time: 300      # s
  dvl:                   # Water Linked A50 class: +-1.01 % of velocity, bottom lock below 50 m
    rate: 7
    noise_sigma: 0.0
    noise_velocity_fraction: 0.0101
    noise_floor: 0.001           # m/s
    scale_factor_sigma: 0.002    # 0.2 % residual scale factor after calibration (estimate)
    misalignment_yaw: 0.0087     # rad: 0.5 deg mounting yaw misalignment (estimate)
    max_altitude: 50
    dropout_episodes_per_hour: 2
    dropout_mean_duration: 20    # s
    lever_arm: [0.3, 0.0, -0.2]  # m: forward and below the vehicle origin
  depth:
    rate: 10
    noise_sigma: 0.3             # kPa = 3 mbar
  usbl:                  # a boat-mounted transceiver above the area's centre
    rate: 1
    noise_sigma: 0.1             # m: the floor
    stuck_probability: 0.0
    transceiver: [100, 75, 0]
    bearing_sigma: 0.0175        # rad: 1 deg (1.7 % of slant range)
    range_sigma: 0.1             # m
    sound_speed_error: 0.0013    # 2 m/s of 1500 m/s
    acoustic_interval: true
    sound_speed: 1500
    processing_time: 0.2         # s
    outlier_probability: 0.01    # multipath
    outlier_sigma: 5
    dropout_probability: 0.05
    lever_arm: [0.0, 0.0, 0.2]   # m: on top of the hull
