# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999574596815, 0.0009999999574596815, 20.792930646321732, 1.767988962035239e-08, 78.61225707877063, 0.005756604712795605, 83.0035742267761, 1.2314038651001688e-05, 0.08976004926571274, 0.004618312361479069, 0.0046180356111180055, 0.004618056992659465, 0.001841163206539559, 1.0001866844646086e-08, 0.004632017532922915]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [4.7090844153781e-05, 4.7090844153781e-05, 4.7090844153781e-05, 5.519036301780495e-08, 5.519036301780495e-08, 5.519036301780495e-08, 0.013846035954222775, 0.013846035954222775, 0.013846035954222775]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [2.1217945213880377e-06]
