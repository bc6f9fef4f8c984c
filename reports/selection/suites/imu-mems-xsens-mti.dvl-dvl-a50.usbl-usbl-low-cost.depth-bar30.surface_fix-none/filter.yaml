# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [6.5075091092942735e-06, 0.11272278632529754, 0.000925468136559309, 0.1446783430835922, 0.1157369314557631, 0.11629987257075752, 0.0011237579539428023, 0.018227310597753652, 0.05702229213239449, 0.14477336470177155, 0.1447723817173893, 0.1447729190656053, 0.145189956449105, 0.14490051732854103, 0.1447732563398692]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [4.917984682803399e-05, 4.917984682803399e-05, 4.917984682803399e-05, 1.8726241410511523e-08, 1.8726241410511523e-08, 1.8726241410511523e-08, 1.7311741326894603e-06, 1.7311741326894603e-06, 1.7311741326894603e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.016345456188874626]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [0.0006533477298723737, 0.0006533477298723737, 0.0006533477298723737]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [268.99226659773586, 268.99226659773586, 5.194579980908455]
