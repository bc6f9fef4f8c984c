# Litter search: a lawnmower survey of a 200 m x 80 m patch of seabed at 3 m altitude (a downward
# camera's footprint), 10 m lanes at 0.5 m/s, for one hour: set mission.survey.duration from
# 1800 s to several hours (once the patch is covered the lanes are flown back). No resurfacing:
# the vehicle navigates on an industrial MEMS AHRS, a low-cost DVL, depth and a compact USBL on
# the support boat. Each figure's source and conversion is beside it; the classes and figures are
# summarised in docs/simulation.md ("Error models").
name: litter-survey-1h
preset: as-intended
seed: 1
truth_rate: 10           # Hz: the truth also has a row at every sensor instant

mission:
  survey:
    area:
      # the first lane (half a spacing in from the edge) starts at the origin, where the vehicle
      # dives with its position known: the map frame's origin, as robot_localization starts
      rectangle: {origin: [0, -5], length: 200, width: 80, heading_deg: 0}
    lane_spacing: 10     # m
    lane_heading_deg: 0  # lanes along x (East)
    duration: 3600       # s of nominal path at mission.speed (turns add a little)
  altitude: 3            # m above the seabed -> depth 27 m
  seabed_depth: 30
  start_at_surface: true
  descent_rate: 0.5
  speed: 0.5             # m/s
  max_acceleration: 0.1
  max_yaw_rate: 0.2      # rad/s
  max_yaw_acceleration: 0.1
  gravity: 9.8
  latitude: 45           # deg (only a gyrocompass's heading accuracy depends on it)

resurfacing:
  mode: none

sensors:
  imu:                   # Table I values, plus an industrial MEMS AHRS's heading (Xsens MTi-300 class: 1 deg RMS)
    rate: 50
    heading_bias_sigma: 0.0122   # rad = 0.7 deg residual compass calibration, drawn per run
    heading_error_sigma: 0.0087  # rad = 0.5 deg Gauss-Markov wander ...
    heading_error_time: 300      # s ... with a 5 min correlation time
  dvl:                   # Water Linked A50 Standard: long-term +-1.01 % of velocity, 0.05-50 m altitude
    rate: 5                      # Hz: the 1.5-14 m range mode (5-6 Hz) at 3 m altitude
    noise_sigma: 0.0             # the per-ping noise is noise_floor below
    scale_factor_sigma: 0.0101   # the +-1.01 % long-term figure read as 1 sigma of a per-run scale error
    noise_floor: 0.01            # m/s per axis per ping (estimate: 0.5-1 cm/s for a 1 MHz DVL)
    misalignment_yaw_sigma: 0.0087  # rad = 0.5 deg uncalibrated mounting yaw (estimate)
    min_altitude: 0.05
    max_altitude: 50
    dropout_episodes_per_hour: 30   # = 3600 s / 120 s mean locked time over sand (estimate)
    dropout_mean_duration: 5        # s (estimate)
    lever_arm: [0.2, 0.0, -0.15]    # m: forward of and below the vehicle origin
  depth:                 # Bar30 class: 3 mbar white noise
    rate: 10
    noise_sigma: 0.3             # kPa = 3 mbar -> 0.3 / 9.80638 = 0.031 m
  usbl:                  # Blueprint SeaTrac X150 class on the support boat above the patch's centre
    rate: 1                      # Hz: the system's cycle, longer when the round trip needs it
    noise_sigma: 0.05            # m per axis: floor (topside position and resolution)
    stuck_probability: 0.0
    transceiver: [100, 35, 0]
    bearing_sigma: 0.0175        # rad = 1 deg bearing accuracy (1.75 % of slant range)
    range_sigma: 0.1             # m (+-0.1 m range accuracy)
    sound_speed_error: 0.0013    # = 2 m/s / 1500 m/s assumed-sound-speed error
    acoustic_interval: true
    sound_speed: 1500            # m/s
    processing_time: 0.2         # s turn-around and processing (estimate: 0.1-0.5 s)
    outlier_probability: 0.05    # multipath in shallow water (estimate: 2-10 %)
    outlier_sigma: 5             # m
    dropout_probability: 0.03    # (estimate: 3 % of pings)
    lever_arm: [0.0, 0.0, 0.2]   # m: transponder on top of the hull
