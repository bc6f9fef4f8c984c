# The study paper-imu-usbl subject to a calibration target: the same horizontal MSE minimised while the
# mean NEES per degree of freedom over the training seeds stays within a factor 1.25 of 1 on the
# horizontal position and on the pose (a design target, not a test; docs/tuning.md, "Consistency
# as a constraint"). paper-imu-usbl-consistent holds the wider chi-square band of its 4 seeds.
name: paper-imu-usbl-calibrated
scenario: ../../configs/scenarios/paper.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-usbl.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
objective: {kind: mse, weights: {x: 1, y: 1}, subject_to: {nees: [horizontal, pose], band: [0.8, 1.25]}}
optimizer: {name: ipopt, max_iterations: 500, max_evaluations: 2000, relative_tolerance: 1.0e-6}
screening: {elasticity_below: 1.0e-6}
starts: {count: 3, spread: 1.0, seed: 1}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
