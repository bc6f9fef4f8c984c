# The study paper-imu-usbl subject to consistency: the same horizontal MSE minimised while the mean
# NEES per degree of freedom over the training seeds stays in its 95 % band, on the horizontal
# position and on the pose (docs/tuning.md, "Consistency as a constraint"). What the unconstrained
# study's filter gains in MSE by misstating its covariance is the difference between the two.
name: paper-imu-usbl-consistent
scenario: ../../configs/scenarios/paper.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-usbl.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
objective: {kind: mse, weights: {x: 1, y: 1}, subject_to: {nees: [horizontal, pose]}}
optimizer: {name: ipopt, max_iterations: 500, max_evaluations: 2000, relative_tolerance: 1.0e-6}
screening: {elasticity_below: 1.0e-6}
starts: {count: 3, spread: 1.0, seed: 1}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
