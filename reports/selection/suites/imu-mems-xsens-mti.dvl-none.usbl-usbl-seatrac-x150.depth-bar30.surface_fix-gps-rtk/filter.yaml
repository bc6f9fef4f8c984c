# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.002115210685674858, 0.0003344065201609485, 0.0008347548647246633, 0.1933556958136682, 0.19918300952154758, 0.19709510394802632, 0.008292234357236689, 0.05168852091621674, 0.015488386563240135, 0.19632415524640212, 0.1963241555114553, 0.1963241554599773, 0.1963226280191311, 0.19632121653957263, 0.19632418799810206]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [2.8383280610104617e-05, 2.8383280610104617e-05, 2.8383280610104617e-05, 1.7024924866019357e-08, 1.7024924866019357e-08, 1.7024924866019357e-08, 1.579678118891779e-06, 1.579678118891779e-06, 1.579678118891779e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0025862109979580806]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [13.995799806023928, 13.995799806023928, 1.180366556700887]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [0.05957273396993508, 0.05957273396993508]
