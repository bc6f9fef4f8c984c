# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.056300670485800966, 0.9546797319340952, 2.4748980425083308e-08, 0.4984721673648381, 0.8236835794065155, 0.38286369447278806, 0.015183640035116358, 0.30590276911438913, 0.008818785155377653, 0.2490860835135026, 0.24908608320602482, 0.2490860819883812, 0.2872649759355183, 0.23404164490974713, 0.24905019196510564]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [1.6634065698031565e-06, 1.6634065698031565e-06, 1.6634065698031565e-06, 1.5814537951352067e-08, 1.5814537951352067e-08, 1.5814537951352067e-08, 1.0637348237579167e-06, 1.0637348237579167e-06, 1.0637348237579167e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.009818020420093273]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [10.553988449997915, 10.553988449997915, 0.25]
