# robot_localization's test1.bag (Clearpath Husky outdoors): its own IMU + wheel-odometry EKF
# (configs/filters/rl-bag1-ekf.yaml, the node's regression parameters) with Q tuned against the
# GPS the filter does not fuse. Trained on the first 60 % of the drive, scored on the rest: the
# GPS (local ENU about the first fix) is aligned onto the filter's odom frame by a 2-D rigid fit
# on the training part only, then applied unchanged to the held-out part.
# Derivative-free: the IMU is mounted with a lever arm (0, -0.3, 0.52), so its acceleration
# measurement takes terms from the filter's state, which the exact gradient does not follow.
name: rl-test1-gps
filter: ../../configs/filters/rl-bag1-ekf.yaml
recordings:
  mapping: ../../configs/recordings/test1.yaml
  train: [../../tests/data/recordings/test1.bag]
  split: {train_until: 0.6}
  reference: {sensor: gps}
free:
  process_noise: {entries: all, bounds: [1e-6, 10]}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: "nlopt:LN_BOBYQA", max_evaluations: 1500, relative_tolerance: 1e-6}
