# The MPI tests' selection (tests/mpi/run_mpi_tests.sh copies it beside filter.yaml, a copy of
# configs/filters/selection-template.yaml): four suites, pruning on.
name: mpi-test
scenario: scenario.yaml
filter: filter.yaml
catalog: catalog.yaml
target: {horizontal_mse: 1.0}
required: [imu, depth]
free:
  process_noise: {entries: [x, y, vx, vy]}
  measurement_scale: {entries: all}
optimizer: {name: ipopt, max_iterations: 6, max_evaluations: 30}
training_seeds: [1, 2, 3]
validation_seeds: [4, 5, 6, 7]
period_search: {method: grid, candidates: [10, 20]}
