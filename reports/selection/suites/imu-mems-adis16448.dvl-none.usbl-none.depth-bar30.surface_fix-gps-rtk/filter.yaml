# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.001007186805252295, 0.00100579198874341, 8.871540840649382e-07, 0.006033933057257153, 0.01928637142946282, 0.0045397752159144844, 0.9620149422068458, 1.6125162902540682, 0.0018523428319130386, 0.004534884073764025, 0.00453486240845393, 0.004534838009454403, 0.0045335636750436946, 0.004530197292727867, 0.004391286102409973]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.9082363898326537e-06, 1.9082363898326537e-06, 1.9082363898326537e-06, 3.0719650125887594e-07, 3.0719650125887594e-07, 3.0719650125887594e-07, 4.422790498267771e-05, 4.422790498267771e-05, 4.422790498267771e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0024935645375628946]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [0.0026610000600305085, 0.0026610000600305085]
