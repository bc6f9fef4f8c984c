# navtune filter configuration tuned by study 'paper-imu-dvl-ukf' (navtune 0.1.0)
node: ukf_localization_node
alpha: 0.0012822006996714883
kappa: 0
beta: 2
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0010011148741854972, 0.001000915463267757, 1.233849531648674e-06, 9.999997038819753, 1.2367228595767974e-06, 0.2995626995228198, 1.0000366929906318e-06, 9.999990701978025, 1.9693400521141436e-05, 0.001199865935411138, 1.236894633548814e-06, 0.036373529045026255, 1.7935098347806502e-05, 8.614104306030745, 0.016706853650448487]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [5.703492765813577e-07, 5.703492765813577e-07, 5.703492765813577e-07, 2.1035352199501764e-07, 2.1035352199501764e-07, 2.1035352199501764e-07, 2.437698640161097e-07, 2.437698640161097e-07, 2.437698640161097e-07]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.00011104824176785882]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [1.3229409052536547, 1.3229409052536547, 1.3229409052536547]
