# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.05257016738522079, 0.90638923914605, 3.19926038355446e-08, 0.48970486580156997, 0.7990283264604243, 0.3783480848139, 0.014405418948832571, 0.29057998094639337, 0.009028648487145505, 0.2487590508963351, 0.24875905059493109, 0.24875904941026025, 0.28589424703669564, 0.2340880092046919, 0.24872417356854254]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.7798898076047911e-06, 1.7798898076047911e-06, 1.7798898076047911e-06, 1.5821087003191373e-08, 1.5821087003191373e-08, 1.5821087003191373e-08, 1.0723859434952636e-06, 1.0723859434952636e-06, 1.0723859434952636e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.00966423551382176]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [10.018379099611202, 10.018379099611202, 0.25]
