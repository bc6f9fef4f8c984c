# navtune filter configuration tuned by study 'paper-imu-dvl-usbl-ukf' (navtune 0.1.0)
node: ukf_localization_node
alpha: 0.1618428438807017
kappa: 0
beta: 2
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [1.3214213497010038e-06, 0.20854892246928308, 1.3214213254053742e-06, 0.29280961876024225, 0.11894602971165907, 0.3174304629468797, 1.3207078571884809e-06, 7.402834815970927, 2.043336684437299e-05, 0.2927294223851847, 0.2927294223988121, 0.29272941725057716, 1.0644273520884083e-05, 0.2927294234908873, 0.2927292792996593]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [8.468995080155032e-06, 8.468995080155032e-06, 8.468995080155032e-06, 1.1573445699999782e-07, 1.1573445699999782e-07, 1.1573445699999782e-07, 7.877877523437491e-08, 7.877877523437491e-08, 7.877877523437491e-08]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.00011660769046360737]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [0.5244422200994813, 0.5244422200994813, 0.5244422200994813]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2010.65191516116, 2010.65191516116, 0.25]
