# navtune filter configuration tuned by study 'paper-imu-dvl-usbl-consistent' (navtune 0.1.0)
tuned_on: {study: "paper-imu-dvl-usbl-consistent", scenario: "paper", preset: "as-run"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.0000001384347897e-08, 0.004953887062142147, 1.1050092056656102e-06, 0.002607435026627447, 0.0019403939715579295, 0.002607118378469199, 9.999998172174615e-09, 0.07664943176638934, 0.0290769728060156, 0.002484141405481466, 0.0024841315319521734, 0.0024840685208333832, 1.5958792938617516e-06, 0.002470305786515852, 0.0024627660201176267]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [9.999999452007832e-08, 9.999999452007832e-08, 9.999999452007832e-08, 3.498547209881515e-07, 3.498547209881515e-07, 3.498547209881515e-07, 1.5999999698663348e-08, 1.5999999698663348e-08, 1.5999999698663348e-08]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [935.8906250206356]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [0.011873248079096167, 0.011873248079096167, 0.011873248079096167]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [24.025205561762203, 24.025205561762203, 0.25]
