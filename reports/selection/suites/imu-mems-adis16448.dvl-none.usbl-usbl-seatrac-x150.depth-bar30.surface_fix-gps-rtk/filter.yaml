# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0002476749711570949, 3.28293264426319e-05, 0.00011786538392314513, 0.14149544088301824, 0.9466812702063785, 0.38095377604792513, 0.40798750963657276, 0.9620541599215614, 0.09580235072941713, 0.31302580155090237, 0.3130259324321572, 0.3130259037028112, 0.31298306521699626, 0.3129685160767719, 0.313022496843844]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [4.3655606250581876e-05, 4.3655606250581876e-05, 4.3655606250581876e-05, 1.1372647236506875e-07, 1.1372647236506875e-07, 1.1372647236506875e-07, 1.580188912437411e-05, 1.580188912437411e-05, 1.580188912437411e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0036900105504079762]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [6.320445006539988, 6.320445006539988, 1.180366556700887]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [0.04527149413222475, 0.04527149413222475]
