# navtune filter configuration tuned by study 'paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none", scenario: "paper+imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [5.5537659251507896e-08, 0.00015559008580631078, 0.01802800669437854, 0.03794801644990593, 0.00012004733890337613, 1.806484399006169e-05, 99.99834934670707, 28.39667572661542, 2.366234158282483, 0.1382118373418092, 0.1385854439306188, 0.138526035267833, 0.06142697299473644, 0.003677874793860473, 0.13843594334959866]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.14949530482323636, 0.14949530482323636, 0.14949530482323636, 1.9008394460902943e-08, 1.9008394460902943e-08, 1.9008394460902943e-08, 0.00014160269579974194, 0.00014160269579974194, 0.00014160269579974194]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.015515276209136836]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [1.1908452498175853e-07, 1.1908452498175853e-07, 1.1908452498175853e-07]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [67158.60835882729, 67158.60835882729, 10.598649194306251]
