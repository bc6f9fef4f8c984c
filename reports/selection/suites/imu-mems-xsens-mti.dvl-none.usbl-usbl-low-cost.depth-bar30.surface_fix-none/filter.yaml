# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0002210846443335195, 0.0010262990682169475, 0.0008054623567429235, 0.0049010187871556385, 0.29382748070019377, 0.22081285929725783, 0.01973572986061886, 0.21331904115440395, 0.327901340222135, 0.20985791576531726, 0.20985792065203734, 0.20985792193124725, 0.2098274545359338, 0.2097759235214823, 0.20986122355762993]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0009416639756631407, 0.0009416639756631407, 0.0009416639756631407, 1.6680163306481773e-08, 1.6680163306481773e-08, 1.6680163306481773e-08, 1.548940748407026e-06, 1.548940748407026e-06, 1.548940748407026e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0012864629679987315]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [128.51505660203543, 128.51505660203543, 5.194579980908455]
