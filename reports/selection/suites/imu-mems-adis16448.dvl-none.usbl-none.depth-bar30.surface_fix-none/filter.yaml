# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999691727027, 0.0009999999691727027, 1.0262872944425674e-05, 2.0794796920587732e-05, 5.605128162460054, 0.023078947570825136, 2.7161677749728605, 5.091545870709907, 0.0043258184589739295, 0.022966371123773588, 0.022970297434920423, 0.02297084602344391, 0.022964286325714633, 0.022881882622143516, 0.02291570042054643]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.7411280725858517e-06, 1.7411280725858517e-06, 1.7411280725858517e-06, 2.095994947082617e-07, 2.095994947082617e-07, 2.095994947082617e-07, 2.969993142847077e-05, 2.969993142847077e-05, 2.969993142847077e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.010893723595911523]
