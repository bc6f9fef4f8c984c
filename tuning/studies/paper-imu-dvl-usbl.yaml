# IMU+DVL+USBL (Table II), as-run preset: tune Q's diagonal and every measurement part's R scale for the
# horizontal MSE on 4 training seeds; validate on 200 held-out seeds (enough to resolve the
# paired differences between studies; see tuning/tuned/README.md). It starts from the paper's
# filter, as a new user's study would.
name: paper-imu-dvl-usbl
scenario: ../../configs/scenarios/paper.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-dvl-usbl.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: ipopt, max_iterations: 500, max_evaluations: 2000, relative_tolerance: 1.0e-6,
            stagnation: {iterations: 10, relative_improvement: 1.0e-5}}
# Parameters the objective barely depends on (at the start and at the first optimum) are reported
# in tuned.yaml; three starts: the configured one, then two perturbed by a factor e^N(0,1) per
# parameter.
screening: {elasticity_below: 1.0e-6}
starts: {count: 3, spread: 1.0, seed: 1}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
