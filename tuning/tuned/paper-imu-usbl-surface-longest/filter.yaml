# navtune filter configuration tuned by study 'paper-imu-usbl-surface-longest' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.8885034864136447e-06, 2.2398588393339396e-06, 9.616571111783431e-05, 1.2150355249155926e-07, 1.4491212066746316e-07, 0.2761076649738034, 1.757198553722261e-08, 0.014753719350664772, 1.7504682253299798e-08, 0.00027919363111741664, 0.0002798255223346547, 0.0002993490669837404, 6.1156865411445915, 9.999999999999982e-09, 2.3752385834584985e-06]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [8.634501246775845e-05, 8.634501246775845e-05, 8.634501246775845e-05, 1.1759482689748163e-07, 1.1759482689748163e-07, 1.1759482689748163e-07, 0.16000000000000014, 0.16000000000000014, 0.16000000000000014]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2500.0000000000023, 2500.0000000000023, 0.25]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [1.3489456789191666e-05, 1.3489456789191666e-05]
