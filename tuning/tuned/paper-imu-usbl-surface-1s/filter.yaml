# navtune filter configuration tuned by study 'paper-imu-usbl-surface-1s' (navtune 0.1.0)
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.00020236417917398835, 0.0009434782154163986, 0.000997121856067743, 3.443325947502052, 2.13432055468973, 0.5347276731588357, 1.8925153425214746e-08, 0.09162133477523995, 0.5558450770917545, 2.371836496165447, 2.37183649612854, 2.371836628300928, 1.3973235113145027e-06, 0.1776021306995839, 2.371833457043566]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [2.9987928496471267e-05, 2.9987928496471267e-05, 2.9987928496471267e-05, 5.7864577443939957e-08, 5.7864577443939957e-08, 5.7864577443939957e-08, 1.9367553512136253e-06, 1.9367553512136253e-06, 1.9367553512136253e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.03959706899094836]

pose1: usbl
pose1_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose1_covariance_source: variances
pose1_variances: [2498.023307072015, 2498.023307072015, 0.25]

pose2: surface_fix
pose2_config: [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false]
pose2_covariance_source: variances
pose2_variances: [0.05627266997141691, 0.05627266997141691]
