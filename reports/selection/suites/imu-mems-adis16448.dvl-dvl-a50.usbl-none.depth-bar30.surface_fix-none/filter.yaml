# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999966056993, 0.0009999999966056993, 0.0009266168636392328, 0.19305351779275096, 0.8852859556200311, 0.2242160252652217, 21.529393487544375, 0.00015582224907162749, 67.47720163313643, 0.21126983567251872, 0.21125629252499262, 0.21122933021116644, 0.20958236196583244, 0.2335886866376858, 0.2111956809720889]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [3.378267409484314e-05, 3.378267409484314e-05, 3.378267409484314e-05, 1.2848325086412547e-07, 1.2848325086412547e-07, 1.2848325086412547e-07, 1.849656943072827e-05, 1.849656943072827e-05, 1.849656943072827e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [2.468260557909577e-05]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [0.00013333847033153887, 0.00013333847033153887, 0.00013333847033153887]
