# navtune filter configuration tuned by study 'paper: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.0035939747712539e-08, 1.4405814412408485e-07, 1.020309872210074e-08, 6.509205708982048, 7.383626534700198e-05, 0.0011052448972982127, 0.00023005712565351595, 9.999999999999982e-09, 3.6490177014956246e-05, 8.143410158945342e-05, 8.142507690709026e-05, 8.143457297451978e-05, 9.999999999999982e-09, 9.999999999999982e-09, 6.87877052367362e-05]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0000024952153298e-07, 1.0000024952153298e-07, 1.0000024952153298e-07, 1.4802321427530563e-06, 1.4802321427530563e-06, 1.4802321427530563e-06, 0.16000000000000014, 0.16000000000000014, 0.16000000000000014]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [4.419163541962789e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [0.5527958131260011, 0.5527958131260011, 2.6138810976562508]
