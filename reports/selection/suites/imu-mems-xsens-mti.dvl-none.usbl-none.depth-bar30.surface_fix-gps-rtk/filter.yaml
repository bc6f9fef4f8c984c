# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009790739642544883, 0.0010354286355393207, 1.3010511221154856e-05, 0.0064448434511344705, 0.0005271212994704455, 0.000983254419909046, 0.007978912532600444, 0.07082167946319229, 0.00017126276604654953, 0.00098085830595892, 0.000980732184270294, 0.0009807361139464235, 0.0009798311086308274, 0.000980711688426498, 0.0009808423523803103]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0003035099637521358, 0.0003035099637521358, 0.0003035099637521358, 4.9634992346604543e-08, 4.9634992346604543e-08, 4.9634992346604543e-08, 4.605144400527603e-06, 4.605144400527603e-06, 4.605144400527603e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.000450181490447127]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [0.005755061802326822, 0.005755061802326822]
