# navtune filter configuration tuned by study 'default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none' (navtune 0.1.0)
tuned_on: {study: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none", scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"}
frequency: 20
sensor_timeout: 0.05
two_d_mode: false
dynamic_process_noise_covariance: false
gravitational_acceleration: 9.8
process_noise_covariance: [0.0009999999939511411, 0.0009999999939511411, 0.000724866312305062, 0.15764696678033838, 0.01218052879704868, 0.14691680214426003, 3.649525000092465, 0.0002102412245122406, 0.8980904412845827, 0.1607272160820324, 0.1607197961047483, 0.16069884907132917, 0.1597722122201285, 0.16505385368327904, 0.1607203636618573]
initial_estimate_covariance: [1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09, 1e-09]

imu0: imu
imu0_config: [false, false, false, true, true, true, false, false, false, true, true, true, true, true, true]
imu0_remove_gravitational_acceleration: true
imu0_covariance_source: variances
imu0_variances: [0.0004479431340767466, 0.0004479431340767466, 0.0004479431340767466, 1.8127277875088703e-08, 1.8127277875088703e-08, 1.8127277875088703e-08, 1.6607971927218453e-06, 1.6607971927218453e-06, 1.6607971927218453e-06]

pose0: depth
pose0_config: [false, false, true, false, false, false, false, false, false, false, false, false, false, false, false]
pose0_covariance_source: variances
pose0_variances: [0.01636417043927652]

twist0: dvl
twist0_config: [false, false, false, false, false, false, true, true, true, false, false, false, false, false, false]
twist0_covariance_source: variances
twist0_variances: [5.695037638831725e-05, 5.695037638831725e-05, 5.695037638831725e-05]
