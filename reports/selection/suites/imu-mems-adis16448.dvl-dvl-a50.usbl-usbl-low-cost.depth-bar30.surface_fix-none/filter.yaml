# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0004017585114053321, 1.4418445819920797e-05, 0.0006776904083120728, 0.2857213763647518, 0.03870470162533345, 0.044465452053022166, 0.06916085051131628, 10.776818400617442, 0.2433145347297497, 0.23923614016615338, 0.23923537610027382, 0.23922453184883796, 0.2267242128328841, 0.23722375077256938, 0.23922034781322538]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.00347892160136599, 0.00347892160136599, 0.00347892160136599, 1.2360814422876102e-07, 1.2360814422876102e-07, 1.2360814422876102e-07, 1.828346215442223e-05, 1.828346215442223e-05, 1.828346215442223e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.022272877344903755]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [4.156179023514799e-05, 4.156179023514799e-05, 4.156179023514799e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [10.656343491096015, 10.656343491096015, 5.194579980908455]
