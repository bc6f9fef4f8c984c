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
# The simulator's models are simpler than the devices: white noise only for the DVL (no scale
# factor or misalignment), the absolute orientation of the IMU as white noise around the truth
# (no slowly wandering heading error), USBL noise independent of range. The ranking between
# options is what the study relies on; the absolute numbers favour DVL suites.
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
      source: "uuv_simulator IMUROSPlugin.hh / imu_snippets.xacro default_imu (https://github.com/uuvsimulator/uuv_simulator); not the datasheet's values, https://github.com/uuvsimulator/uuv_simulator/issues/448; orientation_noise 0.01 rad is uuv's orientation_noise tag (the paper's Table I)"
      verified: true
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

dvl:
  - id: none

  # Low-cost DVL. Long-term accuracy +-1.01 % of velocity (Standard edition; +-0.1 % for the
  # Performance edition), 0.05-50 m altitude, ping rate 4-26 Hz adaptive: 7-8 Hz in the
  # 7.7-36 m range mode, which covers the mission's 15 m altitude (all verified).
  - id: dvl-a50
    label: "Water Linked DVL A50 class (Standard)"
    grade: 1
    price: {amount: 7000, source: "estimate: DVL A50 Standard about USD 6,000-8,000", verified: false}
    accuracy:
      source: "https://waterlinked.github.io/docs/dvl/dvl-a50/ ; https://docs.waterlinked.com/dvl/range-mode/ (accuracy, altitudes, rates)"
      verified: true
    model:
      rate: 7                 # Hz (7.7-36 m range mode: 7-8 Hz)
      noise_sigma: 0.00505    # m/s: 1.01 % of 0.5 m/s
      noise_amplitude: 1
      min_altitude: 0.05      # m
      max_altitude: 50        # m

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
      noise_sigma: 0.0015     # m/s: 0.1 % of 0.5 m/s + 0.1 cm/s
      noise_amplitude: 1
      min_altitude: 0.1       # m
      max_altitude: 75        # m

usbl:
  - id: none

  # Low-cost acoustic positioning with the paper's USBL model: N(0, 0.5 m) per axis, 5 % of the
  # fresh fixes stuck for 10 s, 1 Hz. 0.5 m is about 1 % of a 50 m slant range; the Cerulean ROV
  # Locator's published error model (CEP ~ sqrt(GNSS_CEP^2 + (sin 5.3 deg R)^2), a 10 m scatter
  # band at 110 m slant range, 1 Hz; verified) gives it only at short range.
  - id: usbl-low-cost
    label: "Cerulean ROV Locator class (the paper's USBL model)"
    grade: 1
    price: {amount: 2000, source: "estimate: Cerulean ROV Locator about USD 1,000-3,000", verified: false}
    accuracy:
      source: "estimate: the paper's custom USBL model (sigma 0.5 m, 5 % stuck for 10 s); device error model https://docs.ceruleansonar.com/c/ethernet-rov-locator/accuracy-expectations"
      verified: false
    model:
      rate: 1                 # Hz
      noise_sigma: 0.5        # m per axis
      stuck_probability: 0.05
      stuck_duration: 10      # s
      outlier_probability: 0
      dropout_probability: 0

  # A better micro-USBL. Blueprint Subsea SeaTrac X150: reported resolution 0.1 deg and 0.1 m
  # (verified); accuracy about 1-2 % of slant range (estimate): 0.2 m is 1 % of a 20 m slant
  # range, about the mean over the mission for a transceiver at its start. Fewer stuck fixes
  # than the paper's model (estimate).
  - id: usbl-seatrac-x150
    label: "Blueprint Subsea SeaTrac X150 class micro-USBL"
    grade: 2
    price: {amount: 7500, source: "estimate: SeaTrac X150 with one beacon about USD 5,000-10,000", verified: false}
    accuracy:
      source: "estimate: 1 % of a 20 m slant range, 1 % stuck fixes; resolution from https://blueprintsubsea.com/seatrac/technology.php"
      verified: false
    model:
      rate: 1
      noise_sigma: 0.2
      stuck_probability: 0.01
      stuck_duration: 10
      outlier_probability: 0
      dropout_probability: 0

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
      noise_sigma: 0.03         # m per axis
      depth_threshold: 0.2      # m: the antenna is clear of the water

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
