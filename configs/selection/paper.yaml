# The sensor-suite selection on the paper's 214 s mission (the default before the one-hour
# survey, configs/selection/default.yaml): the cheapest suite from the default catalog whose tuned
# filter keeps the horizontal position MSE (mse_x + mse_y) on the validation seeds, upper 95 %
# bound, at or below the target on the paper's mission. Every suite (one option per kind) is
# tuned on the training seeds; suites with a surface fix also get the longest feasible
# resurfacing period within the bounds.
name: paper
scenario: ../scenarios/paper.yaml        # the mission only: the catalog supplies the sensors
resurfacing:                             # the manoeuvre of the vehicle-GPS option
  ascent_rate: 0.5                       # m/s
  descent_rate: 0.5                      # m/s
  dwell: 10                              # s at the surface
filter: ../filters/selection-template.yaml
catalog: ../sensors/catalog.yaml
# 0.5 m^2 is a horizontal RMS error of 0.71 m: about one length of a small inspection ROV
# (the Mini TORTUGA the paper's project targets is 0.67 m long), enough to find a structure again.
target: {horizontal_mse: 0.5}            # m^2
# A drone's camera and the paper's mission at 5 m depth: every option of the catalog applies.
required: [imu, depth]
search: {prune: true, monotone_shortcut: false}
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
# x, y and z: with x and y alone the optimiser may trade the depth estimate away (nothing
# penalises it), and a suite's filter must keep all three.
objective: {kind: mse, weights: {x: 1, y: 1, z: 1}}
optimizer: {name: ipopt, max_iterations: 60, max_evaluations: 800}
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 20}
# A grid, not bisection: the tuned MSE is neither smooth nor monotone in the period (see the
# README), so every grid period is tuned and the longest feasible one is taken.
period_search: {method: grid, candidates: [10, 20, 40, 80]}
