# The paper's IMU+DVL configuration (Table II) in robot_localization's UKF (ukf_localization_node;
# kappa and beta at its defaults, alpha tuned), as-run preset, tuned as the EKF study paper-imu-dvl
# is (first from that study's tuned EKF, so that the UKF began where the EKF ended); validated on
# the same 200 held-out seeds, so that tuning/tuned/README.md can compare the two tuned filters seed
# by seed. Q is bounded to [1e-6, 10] and alpha is free in [1e-3, 1]: with Q free down to 1e-8 and
# up to 100 (the EKF studies' bounds) and alpha at its default 1e-3, Ipopt found UKFs that fit the
# training seeds and diverged on validation seeds (Q.roll = 54 rad^2/s made P indefinite within a
# second), and at alpha = 1e-3 every evaluation carries 1e-8 of rounding noise from weights of 1e6.
name: paper-imu-dvl-ukf
scenario: ../../configs/scenarios/paper.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-dvl.yaml
node: ukf_localization_node
free:
  process_noise: {entries: all, bounds: [1.0e-6, 1.0e1]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
  ukf: {alpha: {bounds: [1.0e-3, 1.0]}}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: ipopt, max_iterations: 200, max_evaluations: 2000, relative_tolerance: 1.0e-6,
            stagnation: {iterations: 10, relative_improvement: 1.0e-5}}
screening: {elasticity_below: 1.0e-6}   # reported in tuned.yaml
starts: {count: 1}
# Starts from the optimum this study reached before the stopping rule (from the tuned EKF of that
# time, 100 Ipopt iterations at the limit; training objective 0.131662), so that the rule confirms
# it or improves on it. Re-tuned afresh instead, from the re-tuned EKF, the rule stopped it at 0.548
# (the UKF's descents are long and shallow) and the filter diverged on validation seed 1067.
start_values:
  "Q.ax": 1.5763007150715802e-05
  "Q.ay": 9.54074869913758
  "Q.az": 0.016735604084792844
  "Q.pitch": 1.1728425109616889e-06
  "Q.roll": 3.7435261958131205
  "Q.vpitch": 1.1728424974590007e-06
  "Q.vroll": 0.0011994723822280294
  "Q.vx": 1.172854108333898e-06
  "Q.vy": 9.967858908857172
  "Q.vyaw": 0.03640623520564344
  "Q.vz": 3.641092684271732e-05
  "Q.x": 0.001000722833966593
  "Q.y": 0.0010005234128448919
  "Q.yaw": 0.173197238855063
  "Q.z": 1.172841954392227e-06
  "R.imu0.angular_velocity": 1.8257263263550207
  "R.imu0.linear_acceleration": 0.01756631177760779
  "R.imu0.orientation": 0.005670367491441353
  "R.pose0": 0.0010962077864949448
  "R.twist0": 441.2861852647858
  "ukf.alpha": 0.033779501229320524
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
