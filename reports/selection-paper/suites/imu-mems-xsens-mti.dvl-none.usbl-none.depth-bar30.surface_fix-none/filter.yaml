# navtune filter configuration tuned by study 'paper: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999887509844, 0.0009999999887509844, 8.372880870925798, 0.07242591706214337, 40.050216921668486, 0.10164267134632753, 44.72426282792209, 1.2448592161806416e-05, 0.03798791981827925, 0.09959965230577691, 0.09959964694873266, 0.09959965102903476, 0.09997037931932877, 0.014072449328151682, 0.09815707370857095]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [2.5291772155688744e-08, 2.5291772155688744e-08, 2.5291772155688744e-08, 2.0889543728985337e-08, 2.0889543728985337e-08, 2.0889543728985337e-08, 2.600818934009946e-05, 2.600818934009946e-05, 2.600818934009946e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [3.9352736466880285e-06]
