# IMU+USBL with a surface fix every 1 s (Table III), as-run preset: tune Q's diagonal and every measurement part's R scale for the
# horizontal MSE on 4 training seeds; validate on 20 held-out seeds.
name: paper-imu-usbl-surface-1s
scenario: ../../configs/scenarios/paper-surface.yaml
preset: as-run
resurfacing_period: 1
filter: ../../configs/filters/paper-imu-usbl-surface.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: ipopt, max_iterations: 100, max_evaluations: 400, relative_tolerance: 1.0e-6}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 20}
