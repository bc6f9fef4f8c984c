# IMU only (Tables II and IV), as-run preset: tune Q's diagonal and every measurement part's R scale for the
# horizontal MSE on 4 training seeds; validate on 200 held-out seeds (enough to resolve the paired differences between studies; see tuning/tuned/README.md).
name: paper-imu
scenario: ../../configs/scenarios/paper.yaml
preset: as-run
filter: ../../configs/filters/paper-imu.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: ipopt, max_iterations: 100, max_evaluations: 2000, relative_tolerance: 1.0e-6}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
