# navtune filter configuration tuned by study 'paper-imu-usbl-surface-10s' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [5.289046640734915e-05, 2.2977409458267385e-05, 5.501690025385152e-07, 0.018778585730414445, 4.156865155905948e-06, 0.004426741225771108, 8.909437915623353e-07, 0.014315118058218715, 8.461537532895735e-08, 1.5512309890884326e-05, 1.547987963452148e-05, 0.00046976364720205925, 0.627750768672063, 1.0002084886369423e-08, 4.1973983866343704e-08]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0005939842940378973, 0.0005939842940378973, 0.0005939842940378973, 1.9519853028849518e-07, 1.9519853028849518e-07, 1.9519853028849518e-07, 0.15995230197983334, 0.15995230197983334, 0.15995230197983334]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [1.0215649231814152]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2498.251067277132, 2498.251067277132, 0.25]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [5.092852796571961, 5.092852796571961]
