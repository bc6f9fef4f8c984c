# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0012683816139985678, 0.0008613859315978596, 0.0006834575254441734, 0.24262380172929163, 0.2868249901849957, 0.27510436864339893, 0.19118741805920686, 0.627091160939493, 0.0605324508573313, 0.26997918514438035, 0.26997919357631456, 0.2699791903989261, 0.2699732725480165, 0.2699764814289688, 0.2699797084811652]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0001041525384251264, 0.0001041525384251264, 0.0001041525384251264, 1.1905945660620059e-07, 1.1905945660620059e-07, 1.1905945660620059e-07, 1.6537598656477202e-05, 1.6537598656477202e-05, 1.6537598656477202e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0024932518051039225]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [5.710899839237946, 5.710899839237946, 4.897310268497134]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [0.0010881497912496145, 0.0010881497912496145]
