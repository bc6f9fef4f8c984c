# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.002337662650513913, 0.14310290566621936, 0.0008965897146541573, 0.08769531963362279, 0.08232168061125723, 0.4581704240461913, 30.45038317507035, 0.0006220498946339191, 99.99668589582858, 0.1760700925789989, 0.17517533052528372, 0.1759851253511841, 0.12894928850388862, 1.1214852194173772, 0.1751623026832135]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.00020855535586039383, 0.00020855535586039383, 0.00020855535586039383, 1.350463048563533e-07, 1.350463048563533e-07, 1.350463048563533e-07, 4.700169940291345e-06, 4.700169940291345e-06, 4.700169940291345e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.007676354258522499]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [1.0000006353348556e-07, 1.0000006353348556e-07, 1.0000006353348556e-07]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [1.3133088051406353e-06, 1.3133088051406353e-06]
