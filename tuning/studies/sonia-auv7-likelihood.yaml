# SONIA AUV7, IMU + DVL + depth in robot_localization's EKF (configs/filters/sonia-auv7-ekf.yaml),
# Q tuned by the innovation likelihood on the y10 pool run and checked on the x15 run (NIS per
# input before and after). No truth: the recordings are real. R is each message's covariance
# (the mapping's for the DVL and depth), as robot_localization takes it, so only Q is free. The
# filter's frames were fixed after `navtune check` (see its comments); `navtune tune` runs those
# checks on both recordings first.
name: sonia-auv7-likelihood
filter: ../../configs/filters/sonia-auv7-ekf.yaml
recordings:
  mapping: ../../configs/recordings/sonia-auv7.yaml
  train: [../../tests/data/recordings/y10_2017-11-18-22-52-01.bag]
  validate: [../../tests/data/recordings/x15_2017-11-18-22-17-01.bag]
free:
  process_noise: {entries: all, bounds: [1e-6, 10]}
objective: {kind: innovation_nll}
# Ipopt runs to its own optimality test (stagnation off): with the fixed frames the likelihood is
# flat enough near the optimum that the stagnation rule would stop it first.
optimizer: {name: ipopt, max_iterations: 500, max_evaluations: 3000, stagnation: off}
