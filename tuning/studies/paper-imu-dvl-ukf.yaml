# The paper's IMU+DVL configuration (Table II) in robot_localization's UKF (ukf_localization_node;
# kappa and beta at its defaults, alpha tuned), as-run preset, tuned as the EKF study paper-imu-dvl
# is (from the paper's filter); validated on
# the same 200 held-out seeds, so that tuning/tuned/README.md can compare the two tuned filters seed
# by seed. Q is bounded to [1e-6, 10] and alpha is free in [1e-3, 1]: with Q free down to 1e-8 and
# up to 100 (the EKF studies' bounds) and alpha at its default 1e-3, Ipopt found UKFs that fit the
# training seeds and diverged on validation seeds (Q.roll = 54 rad^2/s made P indefinite within a
# second), and at alpha = 1e-3 every evaluation carries 1e-8 of rounding noise from weights of 1e6.
name: paper-imu-dvl-ukf
scenario: ../../configs/scenarios/paper.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-dvl.yaml
node: ukf_localization_node
free:
  process_noise: {entries: all, bounds: [1.0e-6, 1.0e1]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
  ukf: {alpha: {bounds: [1.0e-3, 1.0]}}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: ipopt, max_iterations: 500, max_evaluations: 2000, relative_tolerance: 1.0e-6,
            stagnation: {iterations: 10, relative_improvement: 1.0e-5}}
screening: {elasticity_below: 1.0e-6}   # reported in tuned.yaml
starts: {count: 1}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
