# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.000999999917540313, 0.000999999917540313, 2.0236973228888528e-08, 0.5041098193264627, 1.1823292321851049, 0.005072935265849325, 27.850273262526258, 26.46710599381855, 0.05893338030981847, 0.00013368396846781338, 0.00013434121298573694, 0.00013371190947492151, 0.3993984374122584, 5.672180153923045, 1.0000185556021758e-08]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.1310204445172852e-07, 1.1310204445172852e-07, 1.1310204445172852e-07, 9.492903026471173e-07, 9.492903026471173e-07, 9.492903026471173e-07, 2.276508803149877e-08, 2.276508803149877e-08, 2.276508803149877e-08]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.023360848565480038]
