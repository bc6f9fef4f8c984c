# IMU+USBL with a surface fix every 10 s (Table III), as-run preset: tune Q's diagonal and every
# measurement part's R scale for the position MSE on 4 training seeds; validate on 200 held-out
# seeds (enough to resolve the paired differences between studies; see tuning/tuned/README.md).
name: paper-imu-usbl-surface-10s
scenario: ../../configs/scenarios/paper-surface.yaml
preset: as-run
resurfacing_period: 10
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
# Starts from the optimum this study reached before the stopping rule (from the paper's Q, 100 Ipopt
# iterations at the limit; training objective 0.0066826), so that the rule confirms it or improves
# on it. Re-tuned afresh instead, from the paper's Q with the rule, the filter fitted the training
# seeds about as well (0.006685) and was 2.4 % worse in Y on the validation seeds (paired, 95 % CI
# +/- 0.5 %).
start_values:
  "Q.ax": 0.024303709575742214
  "Q.ay": 9.99999826614263e-09
  "Q.az": 0.00041702940410496994
  "Q.pitch": 2.2020017147027244e-07
  "Q.roll": 1.1720215589906588e-07
  "Q.vpitch": 3.322018694065702e-07
  "Q.vroll": 3.382612300099099e-07
  "Q.vx": 3.841238207633988e-08
  "Q.vy": 0.013251270347641867
  "Q.vyaw": 3.231299216183079e-06
  "Q.vz": 3.539068055366044e-07
  "Q.x": 6.6748673784768265e-06
  "Q.y": 1.5387207423281855e-06
  "Q.yaw": 6.011807948429186e-08
  "Q.z": 1.6974175281017633e-08
  "R.imu0.angular_velocity": 62.28101039830319
  "R.imu0.linear_acceleration": 10000.00076425849
  "R.imu0.orientation": 9999.968919901976
  "R.pose0": 0.0010000056948720028
  "R.pose1": 10000.000572950565
  "R.pose2": 1894.9803466117305
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
