# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0018520485619612178, 0.0011390059386582028, 0.001013141574276853, 0.20835634905098244, 0.21543844979480767, 0.2137623005662785, 0.004269395509374838, 0.04937116631890083, 0.0847030238767277, 0.21332883674823874, 0.21332883687806425, 0.21332883684943227, 0.21332876045588384, 0.21332758606243193, 0.21332886110251567]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [2.8103217557003298e-05, 2.8103217557003298e-05, 2.8103217557003298e-05, 1.6589618085332106e-08, 1.6589618085332106e-08, 1.6589618085332106e-08, 1.5393383317502944e-06, 1.5393383317502944e-06, 1.5393383317502944e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.00200116234427155]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [28.983073141990612, 28.983073141990612, 4.897310268497134]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [0.01882823522676045, 0.01882823522676045]
