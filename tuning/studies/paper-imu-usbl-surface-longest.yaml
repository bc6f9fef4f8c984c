# The longest surface-fix period (the paper's drone camera, no manoeuvre) at which the tuned
# IMU+USBL filter keeps the horizontal MSE (mse_x + mse_y) below 0.05 m^2 with 95 % confidence on
# the validation seeds. Each candidate period is tuned on its own (from the study's start and from
# the best of the other periods' optima). A grid, not a bisection: the tuned MSE is neither smooth
# nor monotone in the period (see the README), then bisection between the longest feasible grid
# period and the next one.
name: paper-imu-usbl-surface-longest
scenario: ../../configs/scenarios/paper-surface.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-usbl-surface.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
# x, y and z: with x and y alone the optimiser traded the depth estimate away (nothing penalised
# it): the 10 s filter tuned that way had a depth MSE of 1.5 m², against 5e-10 m² configured.
objective: {kind: mse, weights: {x: 1, y: 1, z: 1}}
optimizer: {name: ipopt, max_iterations: 500, max_evaluations: 2000, relative_tolerance: 1.0e-6,
            stagnation: {iterations: 10, relative_improvement: 1.0e-5}}
# Parameters the objective barely depends on are reported (tuned.yaml). One start of the study's own
# per period (the paper's filter), beside the best of the other periods' optima (the warm start).
screening: {elasticity_below: 1.0e-6}
starts: {count: 1}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
period_search: {target_horizontal_mse: 0.05, method: grid, candidates: [2, 5, 10, 15, 20, 30, 45, 64], refine: true, tolerance: 2}
