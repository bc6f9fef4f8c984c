# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0004691367479021243, 0.0002280837769765787, 0.0012203949638884542, 0.21119924064199966, 0.22041762918145463, 0.22190456864247066, 0.011277445502177175, 0.07518279203724415, 0.1036661322785833, 0.22008335684081667, 0.2200833569791126, 0.22008335697424733, 0.22007235810332987, 0.22005625124986897, 0.2200833912629488]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [2.8378861934951827e-05, 2.8378861934951827e-05, 2.8378861934951827e-05, 1.6433717833593412e-08, 1.6433717833593412e-08, 1.6433717833593412e-08, 1.525174633938532e-06, 1.525174633938532e-06, 1.525174633938532e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0550947102990097]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [19.995955221539006, 19.995955221539006, 1.2551104827983472]
