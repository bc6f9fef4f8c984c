# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.005593280156901684, 0.6224925978483355, 0.0008369592416036407, 0.11564002868164827, 0.04190075816037345, 0.04263107269819889, 1.4847395440461187e-05, 0.13131097947950174, 0.036743650214332006, 0.11551003593519828, 0.1155057844187845, 0.11551008125953542, 0.11635889960346407, 0.11597239314899446, 0.11550949897620996]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.00025423708322141596, 0.00025423708322141596, 0.00025423708322141596, 2.0083185358395464e-08, 2.0083185358395464e-08, 2.0083185358395464e-08, 1.8569484580491558e-06, 1.8569484580491558e-06, 1.8569484580491558e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.15412765254115995]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [6.945921722773238e-06, 6.945921722773238e-06, 6.945921722773238e-06]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [1668.7119722910838, 1668.7119722910838, 4.897310268497134]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [3.660214607385647e-06, 3.660214607385647e-06]
