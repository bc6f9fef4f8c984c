# navtune filter configuration tuned by study 'paper: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.018206272472778465, 3.297310422969552e-06, 1.3274790466640449e-08, 0.00022563420598331683, 0.031443024877564674, 1.0136471977753549e-08, 0.0002095080582380888, 1.209446858371524e-08, 8.843448379864904e-06, 9.222536641510218e-08, 9.382136913572454e-08, 1.0047425377903482e-08, 1.0000851904212982e-08, 1.0000379339845573e-08, 2.4365375186152514e-07]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [4.080962153465159e-06, 4.080962153465159e-06, 4.080962153465159e-06, 1.631082289661658e-05, 1.631082289661658e-05, 1.631082289661658e-05, 0.1599957822911636, 0.1599957822911636, 0.1599957822911636]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [1.586445571292981e-05]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2.4705996696103756, 2.4705996696103756, 10.598649194306251]
