# The main job's selection (scripts/run_main.sh): the default selection (default.yaml) on the
# same litter survey flown for 10 minutes instead of an hour, with the same sensor models, target
# and tuning, and without the sensitivity table, so that it finishes in minutes on two cores.
# The full one-hour selection: build/navtune select configs/selection/default.yaml --out out/selection-1h
name: quick-sens
scenario: ../scenarios/litter-survey-10min.yaml
resurfacing:                  # the manoeuvre of the vehicle-GPS option, from 27 m
  ascent_rate: 0.5            # m/s
  descent_rate: 0.5           # m/s
  dwell: 20                   # s at the surface: 2 s to a float fix, 8 s more to RTK fixed, then fixes
filter: ../filters/selection-template.yaml
catalog: ../sensors/catalog.yaml
# A drone's camera cannot see a vehicle 27 m down in coastal water.
exclude: [drone-camera]
target: {metric: cep95, max: 2}   # m
required: [imu, depth]
search: {prune: true, monotone_shortcut: false}
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
objective: {kind: mse, weights: {x: 1, y: 1, z: 1}}
# A reduced budget against the paper-mission selection's (4 training seeds, 60 iterations, 20
# validation seeds): one evaluation of an hour-long mission costs what 17 of the paper's do.
optimizer: {name: ipopt, max_iterations: 20, max_evaluations: 200}
training_seeds: {first: 101, count: 2}
validation_seeds: {first: 1001, count: 10}
period_search: {method: grid, candidates: [150, 300]}   # s: surfacing within the 10 minutes
sensitivity: {durations: [300, 600], targets: [1, 2, 5], max_cost: 12000}
