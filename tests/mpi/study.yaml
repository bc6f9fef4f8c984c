# The MPI tests' tuning study (beside study-filter.yaml, a copy of
# configs/filters/paper-imu-dvl.yaml): three training seeds, so that 2 and 3 ranks split them
# unevenly and evenly.
name: mpi-test-study
scenario: scenario.yaml
filter: study-filter.yaml
free:
  process_noise: {entries: [x, y, vx, vy]}
  measurement_scale: {entries: all}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: ipopt, max_iterations: 10, max_evaluations: 60}
training_seeds: [11, 12, 13]
validation_seeds: [21, 22, 23, 24, 25]
