# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0002902080737866105, 9.732646216069949e-05, 9.76821537323405e-05, 0.11243435856784685, 0.46998862155801635, 0.3040365552348658, 0.6570087489160318, 1.474449508338126, 0.20605946681815526, 0.26730756326158606, 0.267307629647711, 0.2673076156715099, 0.2672161718336635, 0.2670228313938178, 0.26729837003233325]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.00010708694360793482, 0.00010708694360793482, 0.00010708694360793482, 1.1939341858597188e-07, 1.1939341858597188e-07, 1.1939341858597188e-07, 1.6607946947856183e-05, 1.6607946947856183e-05, 1.6607946947856183e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.004493427543719073]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [10.17895534055433, 10.17895534055433, 1.2551104827983472]
