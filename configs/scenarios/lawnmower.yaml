# A lawnmower survey of a 60 m x 40 m area in 10 m lanes, resurfacing every 120 s for a GPS
# fix: the vehicle stops, ascends at 0.5 m/s, dwells 15 s at the surface, descends and resumes.
name: lawnmower
preset: as-intended
seed: 7
truth_rate: 100

mission:
  waypoints: [[0, 0], [60, 0], [60, 10], [0, 10], [0, 20], [60, 20], [60, 30], [0, 30], [0, 40], [60, 40]]
  depth: 8
  speed: 0.8
  max_acceleration: 0.1
  max_yaw_rate: 0.25
  max_yaw_acceleration: 0.1
  seabed_depth: 25
  gravity: 9.8

resurfacing:
  mode: manoeuvre
  period: 120            # s submerged between surfacings
  ascent_rate: 0.5       # m/s
  descent_rate: 0.5      # m/s
  dwell: 15              # s at the surface

sensors:
  imu: {}                # Table I values (the defaults)
  dvl:
    max_altitude: 20     # bottom lock lost above 20 m altitude: at the surface (25 m) it has none
  depth: {}
  usbl:
    rate: 1
    outlier_probability: 0.01
    outlier_sigma: 5
    dropout_probability: 0.05
  surface_fix:           # GPS on the vehicle: only while within 0.2 m of the surface
    rate: 1
    noise_sigma: 0.05
    depth_threshold: 0.2
