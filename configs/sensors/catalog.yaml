# The default sensor catalog for the suite selection (configs/selection/default.yaml): for every
# sensor kind the options a suite is built from, with a price, where the price and the accuracy
# come from, and the simulation parameters that model the device (sim::*Spec fields by name;
# a key left out keeps the simulator's default). 3 IMUs x 3 DVLs x 3 USBLs x 1 depth x 3 surface
# fixes = 81 suites.
#
# verified: true  = the number was read in the public source quoted (prices drift: a verified
#                   price is the price on the date of the source, not a quote);
# verified: false = an estimate (a typical or remembered value, or a mapping of a datasheet
#                   figure onto the simulator's model) to check against a current datasheet or
#                   quote before a decision rests on it. Most prices are estimates: few vendors
#                   publish prices. Where a source gives a range, the amount is its midpoint.
#
# Unit conversions used below (comments beside each value show them):
#   gyro noise density:  ND [rad/s/sqrt(Hz)] = ND [deg/s/sqrt(Hz)] * pi/180;
#                        angle random walk ARW [deg/sqrt(h)] = ND [deg/s/sqrt(Hz)] * 60
#   accel noise density: ND [m/s^2/sqrt(Hz)] = ND [ug/sqrt(Hz)] * 9.807e-6;
#                        velocity random walk VRW [m/s/sqrt(h)] = ND [m/s^2/sqrt(Hz)] * 60
#   1 mg = 9.807e-3 m/s^2;  1 deg/h = 4.848e-6 rad/s
#   bias instability B -> the simulator's first-order Gauss-Markov bias with correlation time tau:
#                        random-walk coefficient K ~= B / sqrt(tau/2) (its stationary std is
#                        K sqrt(tau/2) = B); tau kept at the paper's values (gyro 1000 s, accel
#                        300 s) so that the grades differ in K only
#   DVL "% of velocity" -> white noise sigma per axis at the mission speed, 0.5 m/s
#   depth: the simulator adds noise_amplitude x N(0, noise_sigma) in kPa to the pressure and
#          converts back with kpa_per_meter (9.80638 kPa/m): 0.3 kPa = 3 mbar = 0.031 m
# Every noise_amplitude is 1: the catalog's sigmas are physical values (the simulator's
# uuv_simulator defaults would be DVL 2 and depth 0).
#
# Survey error models (docs/simulation.md, "Error models"; figures and sources in the comments):
# every IMU carries its heading reference's errors (a magnetometer AHRS: a per-run bias, the
# residual one- and two-cycle deviation curve of its calibration and a slow Gauss-Markov wander;
# the FOG: gyrocompassing, 1 / cos(latitude)); every DVL a per-run scale factor and mounting yaw,
# per-ping noise and bottom-lock dropouts; every USBL an error that grows with slant range
# (bearing x range, range accuracy, sound speed), multipath outliers and dropouts, and an
# acoustic cycle; the RTK receiver a time to its fixed solution. Conversions used for them:
#   1 deg = 0.017453 rad; a "x deg RMS" or "+-x deg" heading figure is read as 1 sigma;
#   gyrocompass: heading error = eps / (Omega cos L) rad with Omega = 15.041 deg/h, so the
#                simulator's gyrocompass_heading_sigma (rad at the equator) = eps [deg/h] / 15.041;
#   DVL "long-term +-x % of velocity" -> scale_factor_sigma = x / 100 (a bias-type figure, read
#                as 1 sigma of a per-run scale error); per-ping noise -> noise_sigma (m/s per axis);
#   USBL "+-x deg bearing" -> bearing_sigma = x deg in rad (1.75 % of slant range per degree);
#        "+-x m range" -> range_sigma = x m; sound speed 2 m/s wrong in 1500 m/s -> 0.0013.
# Roll and pitch biases (0.2-0.5 deg for these AHRS classes) are left at zero: the simulator
# takes them as fixed values, not per-run draws, and the filter fuses them as they come.
# Mission-specific values the devices share: the DVL and USBL lever arms, and the USBL
# transceiver on the support boat holding station over the survey patch's centre
# (configs/scenarios/litter-survey-1h.yaml). The boat's own position is taken to come from RTK
# GNSS (the 5 cm floor): with a standalone topside receiver (3-5 m CEP) no USBL suite could
# geo-reference better than about 3 m.
currency: USD

# What a resurfacing costs: the mission time lost (the manoeuvre: stop, ascent, dwell, descent,
# restart) is paid at cost_per_hour, over the planned submerged mission hours of the suite's life.
operations:
  cost_per_hour: 150     # vessel and crew
  planned_hours: 300     # submerged mission hours the suite is bought for
  source: "estimate: a small support boat with two crew for an inshore ROV, about USD 1,200 per 8-hour day; not from a public source"

imu:
  # The paper's MEMS: uuv_simulator's default_imu parameters (named after the ADIS16448; its
  # issue 448 notes the values are not the datasheet's), i.e. the simulator's ImuSpec defaults.
  - id: mems-adis16448
    label: "Analog Devices ADIS16448 class MEMS (uuv_simulator's default IMU, the paper's Table I)"
    grade: 1
    price: {amount: 750, source: "estimate: ADIS16448 part about USD 500-1,000", verified: false}
    accuracy:
      source: "uuv_simulator IMUROSPlugin.hh / imu_snippets.xacro default_imu (https://github.com/uuvsimulator/uuv_simulator); not the datasheet's values, https://github.com/uuvsimulator/uuv_simulator/issues/448; orientation_noise 0.01 rad is uuv's orientation_noise tag (the paper's Table I); heading errors: estimates for a magnetometer on a small ROV (Cerulean's 3-5 deg field budget, https://docs.ceruleansonar.com/c/ethernet-rov-locator/accuracy-expectations)"
      verified: false
    model:
      rate: 50                                   # Hz
      noise_amplitude: 1
      gyroscope_noise_density: 3.394e-4          # rad/s/sqrt(Hz) = 0.0194 deg/s/sqrt(Hz), ARW 1.17 deg/sqrt(h)
      gyroscope_random_walk: 3.8785e-5           # rad/s^2/sqrt(Hz)
      gyroscope_bias_correlation_time: 1000.0    # s
      gyroscope_turn_on_bias_sigma: 0.0087       # rad/s = 0.5 deg/s
      accelerometer_noise_density: 0.004         # m/s^2/sqrt(Hz), VRW 0.24 m/s/sqrt(h)
      accelerometer_random_walk: 0.006           # m/s^3/sqrt(Hz)
      accelerometer_bias_correlation_time: 300.0 # s
      accelerometer_turn_on_bias_sigma: 0.196    # m/s^2 = 20 mg
      orientation_noise: 0.01                    # rad (0.57 deg) per axis
      orientation_noise_model: intended
      # Its magnetometer heading on a small ROV, the low-cost preset of the survey error models
      # (estimates: Cerulean budgets 3-5 deg of compass error in the field; thruster wash and
      # cables near the compass): bias 3 deg, one-cycle 3 deg, two-cycle 1 deg, wander 2 deg / 120 s.
      heading_bias_sigma: 0.0524                 # 3 deg
      heading_deviation_one_cycle_sigma: 0.0524  # 3 deg (hard-iron residual)
      heading_deviation_two_cycle_sigma: 0.0175  # 1 deg (soft-iron residual)
      heading_error_sigma: 0.0349                # 2 deg Gauss-Markov wander ...
      heading_error_time: 120                    # s ... with a 2 min correlation time

  # A better MEMS AHRS. Noise: the Xsens MTi-1 figures published in "Characteristics of IMU
  # Xsens MTI-1" (verified); the filter fuses absolute orientation, so the option is priced as an
  # MTi-300 class AHRS (estimate; the bare MTi-1 module is about USD 100-300, also an estimate),
  # whose own datasheet figures are no worse than the MTi-1's.
  - id: mems-xsens-mti
    label: "Xsens MTi class MEMS AHRS (MTi-1 noise figures, MTi-300 class price)"
    grade: 2
    price: {amount: 2250, source: "estimate: MTi-300 class AHRS about USD 1,500-3,000", verified: false}
    accuracy:
      source: "noise densities and bias instabilities of the Xsens MTi-1: https://reference-global.com/article/10.2478/tar-2023-0022?tab=figures-and-tables (verified); accelerometer turn-on bias 2 mg from the MEMS MTi-G column of https://www.hindawi.com/journals/mpe/2013/435286/tab6/ (verified, an older model); gyro turn-on bias 0.2 deg/s and orientation noise 0.005 rad are estimates"
      verified: false
    model:
      rate: 50
      noise_amplitude: 1
      gyroscope_noise_density: 1.2217e-4        # 0.007 deg/s/sqrt(Hz) * pi/180; ARW 0.42 deg/sqrt(h)
      gyroscope_random_walk: 2.168e-6           # B = 10 deg/h = 4.848e-5 rad/s; K = B/sqrt(1000/2)
      gyroscope_bias_correlation_time: 1000.0
      gyroscope_turn_on_bias_sigma: 3.491e-3    # 0.2 deg/s (estimate)
      accelerometer_noise_density: 1.1768e-3    # 120 ug/sqrt(Hz) * 9.807e-6; VRW 0.071 m/s/sqrt(h)
      accelerometer_random_walk: 2.402e-5       # B = 0.03 mg = 2.942e-4 m/s^2; K = B/sqrt(300/2)
      accelerometer_bias_correlation_time: 300.0
      accelerometer_turn_on_bias_sigma: 0.0196  # 2 mg (MTi-G)
      orientation_noise: 0.005                  # rad (0.29 deg) per axis (estimate)
      orientation_noise_model: intended
      # Heading: MTi-300 "1 deg RMS" (verified, datasheet) split as the industrial-AHRS preset
      # (estimates): bias 0.7, one-cycle 0.7, two-cycle 0.3, wander 0.5 deg / 300 s; with the
      # 0.29 deg white noise the RMS over headings is sqrt(0.7^2 + 0.7^2 + 0.3^2 + 0.5^2 + 0.29^2)
      # = 1.2 deg, the datasheet's figure after an in-vehicle field mapping.
      heading_bias_sigma: 0.0122                 # 0.7 deg
      heading_deviation_one_cycle_sigma: 0.0122  # 0.7 deg
      heading_deviation_two_cycle_sigma: 0.0052  # 0.3 deg
      heading_error_sigma: 0.0087                # 0.5 deg ...
      heading_error_time: 300                    # s

  # A tactical-grade fibre-optic-gyro IMU. KVH 1775: 3 FOGs + 3 MEMS accelerometers +
  # magnetometer, 1-5000 Hz output (its technical manual, verified); its ARW and bias
  # instabilities are remembered values (estimates). Accelerometer noise and turn-on biases from
  # the tactical FOG (FSAS) column of the same MEMS-vs-FOG table as above.
  - id: fog-kvh1775
    label: "KVH 1775 class tactical FOG IMU"
    grade: 3
    price: {amount: 30000, source: "estimate: KVH 1775 class about USD 20,000-40,000 (a navigation-grade FOG INS, Phins class, is USD 100,000+)", verified: false}
    accuracy:
      source: "KVH 1775 technical manual https://manualmachine.com/kvhindustries/1775imu/20986824-technical-manual (device make-up, verified); gyro ARW 0.012 deg/sqrt(h), bias instability 0.05 deg/h, accelerometer bias instability 0.05 mg are estimates; VRW 0.03 m/s/sqrt(h), turn-on biases 0.75 deg/h and 1 mg of a tactical FOG IMU (FSAS) from https://www.hindawi.com/journals/mpe/2013/435286/tab6/ (verified, table partly garbled); orientation noise 0.001 rad is an estimate"
      verified: false
    model:
      rate: 50
      noise_amplitude: 1
      gyroscope_noise_density: 3.4907e-6       # ARW 0.012 deg/sqrt(h) / 60 = 2.0e-4 deg/s/sqrt(Hz) * pi/180
      gyroscope_random_walk: 1.0841e-8         # B = 0.05 deg/h = 2.424e-7 rad/s; K = B/sqrt(1000/2)
      gyroscope_bias_correlation_time: 1000.0
      gyroscope_turn_on_bias_sigma: 3.636e-6   # 0.75 deg/h
      accelerometer_noise_density: 5.0e-4      # VRW 0.03 m/s/sqrt(h) / 60
      accelerometer_random_walk: 4.004e-5      # B = 0.05 mg = 4.903e-4 m/s^2; K = B/sqrt(300/2)
      accelerometer_bias_correlation_time: 300.0
      accelerometer_turn_on_bias_sigma: 0.009807  # 1 mg
      orientation_noise: 0.001                 # rad (0.06 deg) per axis (estimate)
      orientation_noise_model: intended
      # Heading by gyrocompassing, no magnetometer: a residual east-gyro bias eps = 0.05 deg/h
      # (its bias instability, estimate) gives eps / (Omega cos L) = 0.05 / 15.041 = 0.0033 rad
      # (0.19 deg) at the equator, 0.27 deg at 45 deg latitude; correlated over the hour.
      gyrocompass_heading_sigma: 0.003324      # rad at the equator
      heading_error_sigma: 0.00087             # 0.05 deg slow wander of the alignment ...
      heading_error_time: 3600                 # s

dvl:
  - id: none

  # Low-cost DVL. Long-term accuracy +-1.01 % of velocity (Standard edition; +-0.1 % for the
  # Performance edition), 0.05-50 m altitude, ping rate 4-26 Hz adaptive: 5-6 Hz in the
  # 1.5-14 m range mode, which covers a survey's 3 m altitude (all verified); per-ping noise,
  # mounting yaw and dropouts are estimates.
  - id: dvl-a50
    label: "Water Linked DVL A50 class (Standard)"
    grade: 1
    price: {amount: 7000, source: "estimate: DVL A50 Standard about USD 6,000-8,000", verified: false}
    accuracy:
      source: "https://waterlinked.github.io/docs/dvl/dvl-a50/ ; https://docs.waterlinked.com/dvl/range-mode/ (accuracy, altitudes, rates); per-ping noise 1 cm/s, 0.5 deg mounting yaw and dropouts over sand are estimates"
      verified: false
    model:
      rate: 5                 # Hz: the 1.5-14 m range mode (5-6 Hz) at a survey's 3 m altitude (verified)
      noise_sigma: 0.01       # m/s per axis per ping (estimate: 0.5-1 cm/s for a 1 MHz DVL)
      noise_amplitude: 1
      scale_factor_sigma: 0.0101      # the +-1.01 % long-term figure read as 1 sigma of a per-run scale error
      misalignment_yaw_sigma: 0.0087  # rad = 0.5 deg uncalibrated mounting yaw (estimate)
      min_altitude: 0.05      # m
      max_altitude: 50        # m
      dropout_episodes_per_hour: 30   # = 3600 s / 120 s mean locked time over sand (estimate)
      dropout_mean_duration: 5        # s (estimate)
      lever_arm: [0.2, 0.0, -0.15]    # m: forward of and below the vehicle origin

  # High-end DVL. Nortek DVL1000: +-0.1 % +-0.1 cm/s long-term and up to about 8 Hz
  # (estimates), bottom track to about 75 m altitude (verified, VideoRay Defender training
  # page). The Teledyne RDI Pathfinder (+-0.4 % +-0.2 cm/s, about USD 25,000-45,000, estimates)
  # is the same class.
  - id: dvl-nortek-dvl1000
    label: "Nortek DVL1000 / Teledyne RDI Pathfinder class"
    grade: 2
    price: {amount: 27500, source: "estimate: Nortek DVL1000 about USD 20,000-35,000", verified: false}
    accuracy:
      source: "estimate: +-0.1 % +-0.1 cm/s, min altitude 0.1 m, 8 Hz; max altitude 75 m from https://download.videoray.com/training/vtl_defender_overview/html/_dvl_nortek_narration.html (verified)"
      verified: false
    model:
      rate: 8                 # Hz
      noise_sigma: 0.003      # m/s per axis per ping (estimate: the high-end DVL class, 0.3 cm/s)
      noise_amplitude: 1
      scale_factor_sigma: 0.001       # +-0.1 % long-term, read as 1 sigma
      misalignment_yaw_sigma: 0.0017  # rad = 0.1 deg: mounting yaw after a calibration (estimate)
      min_altitude: 0.1       # m
      max_altitude: 75        # m
      dropout_episodes_per_hour: 30   # the same seabed as the A50's (estimate)
      dropout_mean_duration: 5        # s
      lever_arm: [0.2, 0.0, -0.15]

usbl:
  - id: none

  # Low-cost acoustic positioning. Cerulean ROV Locator: +-2 deg of bearing at 110 m slant range
  # (about 90 % of its error), range error about 0.5 m, 1 Hz (verified); so 3.5 % of slant range
  # across the line of sight, plus the paper's stuck fixes (5 % of fresh fixes held for 10 s).
  - id: usbl-low-cost
    label: "Cerulean ROV Locator class (2 deg bearing, the paper's stuck fixes)"
    grade: 1
    price: {amount: 2000, source: "estimate: Cerulean ROV Locator about USD 1,000-3,000", verified: false}
    accuracy:
      source: "bearing and range accuracy: https://docs.ceruleansonar.com/c/ethernet-rov-locator/accuracy-expectations (verified); stuck fixes: the paper's model; outliers, dropouts, sound-speed error and turn-around time: estimates"
      verified: false
    model:
      rate: 1                 # Hz: the system's cycle, longer when the acoustic round trip needs it
      noise_sigma: 0.05       # m per axis: the floor (the boat's RTK position)
      stuck_probability: 0.05 # the paper's stuck fixes (5 % of fresh fixes, 10 s)
      stuck_duration: 10      # s
      transceiver: [100, 35, 0]
      bearing_sigma: 0.0349   # rad = 2 deg: "+-2 deg at 110 m", about 90 % of its error (verified)
      range_sigma: 0.5        # m: "range error about 0.5 m" (verified)
      sound_speed_error: 0.0013   # 2 m/s / 1500 m/s
      acoustic_interval: true
      sound_speed: 1500
      processing_time: 0.2    # s (estimate: 0.1-0.5 s)
      outlier_probability: 0.05   # multipath in shallow water (estimate: 2-10 %)
      outlier_sigma: 5        # m
      dropout_probability: 0.03   # (estimate: 3 % of pings)
      lever_arm: [0.0, 0.0, 0.2]  # m: transponder on top of the hull

  # A better micro-USBL. Blueprint Subsea SeaTrac X150: reported resolution 0.1 deg and 0.1 m
  # (verified); accuracy about +-1 deg of bearing and +-0.1 m of range (second-hand: 1.75 % of
  # slant range). Fewer stuck fixes than the paper's model (estimate).
  - id: usbl-seatrac-x150
    label: "Blueprint Subsea SeaTrac X150 class micro-USBL"
    grade: 2
    price: {amount: 7500, source: "estimate: SeaTrac X150 with one beacon about USD 5,000-10,000", verified: false}
    accuracy:
      source: "estimate: 1 deg bearing and 0.1 m range (second-hand figures), 1 % stuck fixes, outliers and dropouts as the low-cost USBL's; resolution from https://blueprintsubsea.com/seatrac/technology.php"
      verified: false
    model:
      rate: 1
      noise_sigma: 0.05       # m per axis: the floor (the boat's RTK position)
      stuck_probability: 0.01
      stuck_duration: 10
      transceiver: [100, 35, 0]
      bearing_sigma: 0.0175   # rad = 1 deg ("angle about +-1 deg", second-hand): 1.75 % of slant range
      range_sigma: 0.1        # m (+-0.1 m when the sound speed is right, second-hand)
      sound_speed_error: 0.0013
      acoustic_interval: true
      sound_speed: 1500
      processing_time: 0.2
      outlier_probability: 0.05
      outlier_sigma: 5
      dropout_probability: 0.03
      lever_arm: [0.0, 0.0, 0.2]

depth:
  # Blue Robotics Bar30 (TE MS5837-30BA): 0.2 mbar resolution = 2 mm of water, 0-30 bar
  # (verified); absolute accuracy +-50-200 mbar, short-term mm to cm (estimates). Modelled as
  # white noise of 3 mbar (3 cm), the paper's 9.80638 kPa/m.
  - id: bar30
    label: "Blue Robotics Bar30 class pressure sensor"
    grade: 1
    price: {amount: 68, source: "https://www.umbcrobosub.com/2018/09/01/roll-your-own-depth-sensor/ (USD 68 in 2018; about USD 85 today, estimate)", verified: true}
    accuracy:
      source: "estimate: 3 mbar white noise; resolution 0.2 mbar and range from https://www.umbcrobosub.com/2018/09/01/roll-your-own-depth-sensor/ and https://novapart.co/products/MS583730BA01-50/pressure-sensor-30-bar-digital-sealed-gauge-3-v/"
      verified: false
    model:
      rate: 10                  # Hz
      noise_sigma: 0.3          # kPa = 3 mbar -> 0.3 / 9.80638 = 0.031 m
      noise_amplitude: 1
      standard_pressure: 101.325  # kPa
      kpa_per_meter: 9.80638

surface_fix:
  - id: none

  # RTK GNSS on the vehicle: fixes only after a resurfacing manoeuvre (the mission time lost
  # comes from the manoeuvre: stop, ascent, dwell, descent, restart). u-blox C94-M8P base and
  # rover kit, "cm-level accuracy in good environments" (verified vendor claim, as quoted in the
  # review), EUR 359 in 2017 (verified; USD at 1.09 per EUR). sigma 3 cm per axis is an estimate.
  # Graded above the drone camera: each surfacing gives ~dwell x 1 Hz fixes of 3 cm.
  - id: gps-rtk
    label: "RTK GNSS on the vehicle (u-blox C94-M8P class), resurfacing manoeuvre"
    grade: 2
    method: vehicle_gps
    time_lost_per_fix: auto
    price: {amount: 391, source: "https://www.calvert.ch/maurice/2017/08/28/ublox-c94-m8p-rtk-gps-review-performance-evaluation/ (EUR 359, 2016-17, at 1.09 USD/EUR)", verified: true}
    accuracy:
      source: "estimate: sigma 0.03 m per axis for the vendor's cm-level claim quoted in https://www.calvert.ch/maurice/2017/08/28/ublox-c94-m8p-rtk-gps-review-performance-evaluation/"
      verified: false
    model:
      rate: 1                   # Hz while at the surface
      noise_sigma: 0.03         # m per axis (RTK fixed)
      depth_threshold: 0.2      # m: the antenna is clear of the water
      time_to_fix: 2            # s to a first (float) solution after surfacing (hot start 1-3 s, verified class figure)
      time_to_fixed: 8          # s more to RTK fixed (estimate: under 10 s with multi-GNSS)
      float_sigma: 0.3          # m per axis while float (estimate: 0.1-0.5 m)

  # The paper's surface sensor: a drone's camera sees the vehicle while it works, a fix every
  # period with no manoeuvre (sigma 0.05 m, the paper's Table III). No mission time lost, but a
  # drone and its pilot for the whole mission.
  - id: drone-camera
    label: "Drone camera fix (the paper's surface sensor), drone and pilot"
    grade: 1
    method: drone_camera
    time_lost_per_fix: 0
    cost_per_hour: 60
    price: {amount: 2500, source: "estimate: a camera drone of the DJI Mavic class with spare batteries; pilot USD 60/h also an estimate", verified: false}
    accuracy:
      source: "estimate: the paper's simulated surface sensor (sigma 0.05 m), not a measured drone-camera accuracy"
      verified: false
    model:
      noise_sigma: 0.05         # m per axis
