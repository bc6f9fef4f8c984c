# navtune filter configuration tuned by study 'default: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0032268700779265625, 0.00041530947472328156, 5.5534610913022766e-05, 0.008331065830698476, 0.3475318925577084, 0.3551383583582829, 0.6135687047745346, 1.610723542243973, 0.12321760941269211, 0.2871239594797709, 0.28712411953336453, 0.2871240572131241, 0.2869724859552078, 0.2867522105940995, 0.2871288818169096]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0012917122079516314, 0.0012917122079516314, 0.0012917122079516314, 1.1677767905997392e-07, 1.1677767905997392e-07, 1.1677767905997392e-07, 1.6250022020408455e-05, 1.6250022020408455e-05, 1.6250022020408455e-05]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.0012534726237869956]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [17.1991622378113, 17.1991622378113, 5.194579980908455]
