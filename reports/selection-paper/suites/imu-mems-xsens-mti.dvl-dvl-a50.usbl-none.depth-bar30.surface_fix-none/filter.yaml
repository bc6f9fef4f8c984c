# navtune filter configuration tuned by study 'paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999935411722, 0.0009999999935411722, 1.154686955575679e-08, 0.011796979697026169, 0.14384450526152048, 0.22853568202137248, 2.164816234594519e-06, 18.89054613271617, 0.006490026808560783, 0.15395131300608214, 0.1539584839603078, 0.15400910011635083, 0.19183115318346175, 0.17374309465562326, 0.15320317513681941]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.03431678299891853, 0.03431678299891853, 0.03431678299891853, 1.8382601860385388e-08, 1.8382601860385388e-08, 1.8382601860385388e-08, 1.0894692772264133e-06, 1.0894692772264133e-06, 1.0894692772264133e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.43162962432767005]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [2.89045001598203e-06, 2.89045001598203e-06, 2.89045001598203e-06]
