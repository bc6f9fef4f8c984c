# navtune filter configuration tuned by study 'paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.0020557043723565e-08, 1.3709824423516177e-07, 0.00010039585583649895, 1.966723929114462e-05, 2.8222170309203885e-05, 1.0152059223831845e-05, 0.0005227314450409257, 0.001301047658074746, 1.5588305756491134e-05, 2.2812801933815988e-05, 2.2896477014612203e-05, 2.3435409846259668e-05, 2.3984636537126488e-05, 2.5999237444350436e-05, 2.286026616894374e-05]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.06676091579387579, 0.06676091579387579, 0.06676091579387579, 2.6777344935854146e-07, 2.6777344935854146e-07, 2.6777344935854146e-07, 2.006420866349666e-05, 2.006420866349666e-05, 2.006420866349666e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0014414882806228042]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [5.217353689268014e-06, 5.217353689268014e-06, 5.217353689268014e-06]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [0.603515450957386, 0.603515450957386, 2.6138810976562508]
