# navtune filter configuration tuned by study 'paper-imu-usbl-surface-10s' (navtune 0.1.0)
tuned_on: {study: "paper-imu-usbl-surface-10s", scenario: "paper-surface", preset: "as-run"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [8.774783301499625e-06, 2.6587370288193986e-06, 0.006634021315768603, 2.0703571045984493e-07, 8.062524773995131e-07, 56.05126328343063, 1.8513618202369823e-08, 0.013057815670612505, 4.081367858953938e-07, 7.285294236788297e-07, 7.034297335201929e-07, 6.638132548618961e-08, 0.014528269464794066, 9.999999999999982e-09, 5.607279265526091e-05]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0000000000000009, 1.0000000000000009, 1.0000000000000009, 1.2679494855100866e-07, 1.2679494855100866e-07, 1.2679494855100866e-07, 0.16000000000000014, 0.16000000000000014, 0.16000000000000014]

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
pose2_variances: [4.817423021718722, 4.817423021718722]
