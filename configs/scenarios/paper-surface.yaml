# The paper's experiment (Maer, Tamas, Busoniu 2022): a rectangular mission driven once,
# returning close to its start, with the sensors and Table I values. Preset "as-intended":
# every noise Table I lists applies. This variant adds the paper's surface sensor (Table III):
# a drone's camera or GPS reporting every `period` seconds with no manoeuvre.
name: paper-surface
preset: as-intended
seed: 1
truth_rate: 100          # Hz

mission:
  # Rectangle 30 m x 20 m, ending 2 m short of the start ("returning close to the start").
  waypoints: [[0, 0], [30, 0], [30, 20], [0, 20], [0, 2]]
  depth: 5               # m
  start_at_surface: true # launched at the surface: dives to depth, then drives the rectangle
  descent_rate: 0.5      # m/s
  speed: 0.5             # m/s cruise along track
  max_acceleration: 0.1  # m/s^2
  max_yaw_rate: 0.2      # rad/s
  max_yaw_acceleration: 0.1   # rad/s^2
  seabed_depth: 20       # m (flat); the DVL keeps bottom lock below max_altitude
  gravity: 9.8           # m/s^2, Gazebo's world

resurfacing:
  mode: periodic         # a surface fix every period, no manoeuvre (the paper's simplified mode)
  period: 5              # s (the paper ran 1, 5 and 10 s)

sensors:
  imu:                   # Table I (uuv_simulator's default_imu values), 50 Hz
    rate: 50
    gyroscope_noise_density: 3.394e-4
    gyroscope_random_walk: 3.8785e-5
    gyroscope_bias_correlation_time: 1000.0
    gyroscope_turn_on_bias_sigma: 0.0087
    accelerometer_noise_density: 0.004
    accelerometer_random_walk: 0.006
    accelerometer_bias_correlation_time: 300.0
    accelerometer_turn_on_bias_sigma: 0.196
    orientation_noise: 0.01
  dvl:                   # Table I: sigma 0.05 m/s, amplitude 2 -> 0.1 m/s per axis
    rate: 7
    noise_sigma: 0.05
    noise_amplitude: 2
  depth:                 # Table I: sigma 3 kPa; 101.325 kPa at the surface, 9.80638 kPa/m
    rate: 10
    noise_sigma: 3.0
    standard_pressure: 101.325
    kpa_per_meter: 9.80638
  usbl:                  # the paper's custom model: N(0, 0.5 m), 5 % stuck for 10 s
    rate: 1
    noise_sigma: 0.5
    stuck_probability: 0.05
    stuck_duration: 10
  surface_fix:           # ground truth + N(0, 0.05 m) on x and y
    noise_sigma: 0.05
