# The default sensor-suite selection: a SeaClear-like litter survey (configs/scenarios/
# litter-survey-1h.yaml: a 200 m x 80 m patch at 3 m altitude, 27 m deep, one hour at 0.5 m/s).
# The answer is the cheapest suite of the default catalog whose tuned filter geo-references the
# vehicle well enough to find a logged item again: CEP95 of the horizontal error <= 2 m, pooled
# over every time sample of the held-out validation missions (2 m: the footprint of a downward
# camera at 3 m altitude is about 3 m wide, so an item logged within 2 m is in view when the
# vehicle returns). Every suite is tuned on the training seeds; suites with the vehicle's RTK
# receiver resurface on a grid of periods and take the longest one that meets the target.
# `sensitivity` adds the table a team reads before buying: the cheapest suite for each survey
# duration and CEP95 bound (see docs/selection.md).
#
# Run time on two cores: see the README (the main job runs the 10-minute configs/selection/quick.yaml).
name: default
scenario: ../scenarios/litter-survey-1h.yaml   # the mission only: the catalog supplies the sensors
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
period_search: {method: grid, candidates: [1800]}   # s: one surfacing per half hour (each costs about 2.5 min from 27 m)
# Suites are tuned on the one-hour survey; each duration re-validates them on its own missions.
# max_cost: a small team's budget for the navigation sensors and the surfacing time.
sensitivity: {durations: [600, 1800, 3600, 10800], targets: [0.5, 1, 2, 5], max_cost: 16000}
