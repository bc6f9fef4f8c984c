# navtune filter configuration tuned by study 'paper-imu' (navtune 0.1.0)
tuned_on: {study: "paper-imu", scenario: "paper", preset: "as-run"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0007885997463316784, 0.0032224195905372773, 1.000102266823094e-08, 19.704421971287385, 3.4338707097429114e-08, 0.04877814939332544, 9.308055010690503e-07, 100.00000000000004, 1.0008527201485678e-08, 0.029924126672149762, 0.03204827744304445, 0.045218886269724576, 0.0006375317624196635, 9.999999999999982e-09, 1.2214969744227364]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [2.279964054195281e-07, 2.279964054195281e-07, 2.279964054195281e-07, 9.372049592714265e-08, 9.372049592714265e-08, 9.372049592714265e-08, 0.16000000000000014, 0.16000000000000014, 0.16000000000000014]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [9.358905733103337e-05]
