# The paper's IMU+DVL+USBL configuration (Table II) in robot_localization's UKF
# (ukf_localization_node; kappa and beta at its defaults, alpha tuned), as-run preset, tuned as the
# EKF study paper-imu-dvl-usbl is (first from that study's tuned EKF, so that the UKF began where
# the EKF ended); validated on the same 200 held-out seeds, so that tuning/tuned/README.md can
# compare the two tuned filters seed by seed. Q is bounded to [1e-6, 10] and alpha is free in [1e-3,
# 1]: with Q free down to 1e-8 and up to 100 (the EKF studies' bounds) and alpha at its default
# 1e-3, Ipopt found UKFs that fit the training seeds and diverged on validation seeds (Q.roll = 54
# rad^2/s made P indefinite within a second), and at alpha = 1e-3 every evaluation carries 1e-8 of
# rounding noise from weights of 1e6.
name: paper-imu-dvl-usbl-ukf
scenario: ../../configs/scenarios/paper.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-dvl-usbl.yaml
node: ukf_localization_node
free:
  process_noise: {entries: all, bounds: [1.0e-6, 1.0e1]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
  ukf: {alpha: {bounds: [1.0e-3, 1.0]}}
objective: {kind: mse, weights: {x: 1, y: 1}}
optimizer: {name: ipopt, max_iterations: 200, max_evaluations: 2000, relative_tolerance: 1.0e-6,
            stagnation: {iterations: 10, relative_improvement: 1.0e-5}}
# One start (the UKF replays cost about 8x the EKF's, so perturbed starts were not affordable here).
screening: {elasticity_below: 1.0e-6}   # reported in tuned.yaml
starts: {count: 1}
# Starts from the optimum this study reached before the stopping rule (from the tuned EKF of that
# time, Ipopt's restoration phase failing; training objective 0.0903119), so that the rule confirms
# it or improves on it. Re-tuned afresh instead, from the re-tuned EKF, the rule stopped it at
# 0.0974, 8.5 % worse in X and 6.2 % in Y on the validation seeds (paired, 95 % CI +/- 2.9 % and 1.8
# %).
start_values:
  "Q.ax": 9.559298129548314e-06
  "Q.ay": 8.467281782430101
  "Q.az": 0.012630333724833269
  "Q.pitch": 1.3038044136119637e-06
  "Q.roll": 2.986643181080463
  "Q.vpitch": 1.904650885786022e-06
  "Q.vroll": 0.0011868149429880132
  "Q.vx": 1.3032758231503794e-06
  "Q.vy": 7.63276749875288
  "Q.vyaw": 0.02448329080198391
  "Q.vz": 1.700295691107728e-05
  "Q.x": 1.3038045211283974e-06
  "Q.y": 0.2101411609636827
  "Q.yaw": 0.09386243544689654
  "Q.z": 1.3038043075778645e-06
  "R.imu0.angular_velocity": 2.0011009893650824
  "R.imu0.linear_acceleration": 0.004248412739494064
  "R.imu0.orientation": 0.0012969535209593935
  "R.pose0": 0.0012281382379334001
  "R.pose1": 8123.905880631364
  "R.twist0": 211.7038425903025
  "ukf.alpha": 0.14920152334886178
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
