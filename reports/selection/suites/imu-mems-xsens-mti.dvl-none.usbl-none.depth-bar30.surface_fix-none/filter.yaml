# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999246325122, 0.0009999999246325122, 9.025114969403808e-05, 0.00039100032119434805, 0.0009958342079857902, 0.0005872660397150864, 0.00494874203388809, 0.2402122852089935, 0.00012379976092061708, 0.0005871596496521829, 0.0005871627592204158, 0.0005871621638207536, 0.0005874146239155425, 0.0005871142916678045, 0.0005871468921613738]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.00037934890708994336, 0.00037934890708994336, 0.00037934890708994336, 6.077002932958505e-08, 6.077002932958505e-08, 6.077002932958505e-08, 5.6339816177423756e-06, 5.6339816177423756e-06, 5.6339816177423756e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0002965501098390617]
