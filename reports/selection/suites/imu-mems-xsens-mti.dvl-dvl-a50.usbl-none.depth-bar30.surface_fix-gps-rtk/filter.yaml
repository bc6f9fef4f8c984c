# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-gps-rtk"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0007428735233006186, 0.00073540037019379, 0.0010000582409625308, 0.1877522140865203, 0.1735661110834609, 0.17950767917656138, 0.023474347942545853, 0.021109378892487964, 0.28597813150997015, 0.19216919286751985, 0.19215412455944905, 0.1921600198781963, 0.1911227082994539, 0.19819270881340975, 0.19215577491210775]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [3.486198075112746e-05, 3.486198075112746e-05, 3.486198075112746e-05, 1.714465778694387e-08, 1.714465778694387e-08, 1.714465778694387e-08, 1.5511304794406687e-06, 1.5511304794406687e-06, 1.5511304794406687e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.13173012801919362]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [0.007844003259367776, 0.007844003259367776, 0.007844003259367776]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [9.745444480747224e-06, 9.745444480747224e-06]
