# IMU+USBL with a surface fix every 10 s (Table III), as-run preset: tune Q's diagonal and every
# measurement part's R scale for the position MSE on 4 training seeds; validate on 200 held-out
# seeds (enough to resolve the paired differences between studies; see tuning/tuned/README.md).
name: paper-imu-usbl-surface-10s
scenario: ../../configs/scenarios/paper-surface.yaml
preset: as-run
resurfacing_period: 10
filter: ../../configs/filters/paper-imu-usbl-surface.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
# x, y and z: with x and y alone the optimiser traded the depth estimate away (nothing penalised
# it): the 10 s filter tuned that way had a depth MSE of 1.5 m², against 5e-10 m² configured.
objective: {kind: mse, weights: {x: 1, y: 1, z: 1}}
optimizer: {name: ipopt, max_iterations: 500, max_evaluations: 2000, relative_tolerance: 1.0e-6,
            stagnation: {iterations: 10, relative_improvement: 1.0e-5}}
screening: {elasticity_below: 1.0e-6}   # reported in tuned.yaml
starts: {count: 1}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
