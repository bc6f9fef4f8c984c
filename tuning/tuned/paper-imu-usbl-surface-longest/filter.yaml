# navtune filter configuration tuned by study 'paper-imu-usbl-surface-longest' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.899227144245244e-06, 2.2530142772959464e-06, 9.57539751886887e-05, 1.1841465703231268e-07, 1.462551756430398e-07, 0.2758894471729639, 1.9071109800140767e-08, 0.014759660638226665, 1.7338341642533782e-08, 0.0002791806653977779, 0.0002798123299520088, 0.0002993356163808676, 6.54825517809567, 9.999998738791182e-09, 2.3643637664718743e-06]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [8.493317325133931e-05, 8.493317325133931e-05, 8.493317325133931e-05, 1.1633967378167825e-07, 1.1633967378167825e-07, 1.1633967378167825e-07, 0.15999997853602238, 0.15999997853602238, 0.15999997853602238]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.359036258945395e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2500.00003636657, 2500.00003636657, 0.25]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [1.3530690720455742e-05, 1.3530690720455742e-05]
