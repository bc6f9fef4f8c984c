# IMU+USBL with a surface fix every 5 s (Table III), as-run preset: tune Q's diagonal and every
# measurement part's R scale for the position MSE on 4 training seeds; validate on 200 held-out
# seeds (enough to resolve the paired differences between studies; see tuning/tuned/README.md).
name: paper-imu-usbl-surface-5s
scenario: ../../configs/scenarios/paper-surface.yaml
preset: as-run
resurfacing_period: 5
filter: ../../configs/filters/paper-imu-usbl-surface.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
# x, y and z: with x and y alone the optimiser traded the depth estimate away (nothing penalised
# it): the 10 s filter tuned that way had a depth MSE of 1.5 m², against 5e-10 m² configured.
objective: {kind: mse, weights: {x: 1, y: 1, z: 1}}
optimizer: {name: ipopt, max_iterations: 200, max_evaluations: 2000, relative_tolerance: 1.0e-6,
            stagnation: {iterations: 10, relative_improvement: 1.0e-5}}
screening: {elasticity_below: 1.0e-6}   # reported in tuned.yaml
starts: {count: 1}
# Starts from the optimum this study reached before the stopping rule (from the paper's Q, Ipopt's
# optimal solution; training objective 0.00387822), so that the rule confirms it or improves on it.
# Re-tuned afresh instead, (from the tuned 10 s filter) with the rule, it fitted the training seeds
# better (0.003801) and was 4.1 % worse in X on the validation seeds (paired, 95 % CI +/- 1.3 %).
start_values:
  "Q.ax": 0.7191726454757127
  "Q.ay": 9.999999999999982e-09
  "Q.az": 0.3040513201349702
  "Q.pitch": 0.20340893201066998
  "Q.roll": 0.21953336716602878
  "Q.vpitch": 0.20476734308197686
  "Q.vroll": 0.20476734308197744
  "Q.vx": 3.869658575965611e-08
  "Q.vy": 0.012484085407383902
  "Q.vyaw": 0.2047662597443114
  "Q.vz": 0.021661482223373472
  "Q.x": 1.1469125887832437e-08
  "Q.y": 8.887549900045258e-06
  "Q.yaw": 0.0053845733147026625
  "Q.z": 0.0010018286145812788
  "R.imu0.angular_velocity": 1.1283665509169634
  "R.imu0.linear_acceleration": 9999.999677668608
  "R.imu0.orientation": 3.242073553533766
  "R.pose0": 0.15552922947948034
  "R.pose1": 9999.99944529091
  "R.pose2": 2441.4002037424216
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
