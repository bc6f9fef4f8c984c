# The paper's IMU+DVL+USBL configuration (Table II) in robot_localization's UKF
# (ukf_localization_node, its default alpha, kappa, beta), as-run preset, tuned as the EKF study
# paper-imu-dvl-usbl is and started from that study's tuned EKF, so that the UKF begins where the EKF
# ended; validated on the same 200 held-out seeds, so that tuning/tuned/README.md can compare the
# two tuned filters seed by seed.
name: paper-imu-dvl-usbl-ukf
scenario: ../../configs/scenarios/paper.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-dvl-usbl.yaml
node: ukf_localization_node
start_from: ../tuned/paper-imu-dvl-usbl/tuned.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: ipopt, max_iterations: 100, max_evaluations: 2000, relative_tolerance: 1.0e-6}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
