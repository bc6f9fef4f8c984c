# navtune filter configuration tuned by study 'paper-imu-surface-30s' (navtune 0.1.0)
tuned_on: {study: "paper-imu-surface-30s", scenario: "paper-surface", preset: "as-run"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [100.00000000000004, 40.835898613582636, 2.5491722220699316e-08, 1.0655226357494838, 1.0000008419766867e-08, 0.008443354513691163, 6.679290068142892e-08, 11.17087171570234, 1.9935402329726186e-06, 0.008768447133644306, 0.00046344593191678896, 0.008769129794977359, 2.866777635961035, 9.999999999999982e-09, 0.28797393797237925]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.0000000698059415e-07, 1.0000000698059415e-07, 1.0000000698059415e-07, 0.0011519235576249313, 0.0011519235576249313, 0.0011519235576249313, 0.16000000000000014, 0.16000000000000014, 0.16000000000000014]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]

pose1: surface_fix
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [25.00000000000003, 25.00000000000003]
