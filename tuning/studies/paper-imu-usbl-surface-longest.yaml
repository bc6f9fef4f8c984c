# The longest surface-fix period (the paper's drone camera, no manoeuvre) at which the tuned
# IMU+USBL filter keeps the horizontal MSE (mse_x + mse_y) below 0.05 m^2 with 95 % confidence on
# the validation seeds. Each candidate period is tuned on its own (from the study's start and from
# the best of the other periods' optima). A grid, not a bisection: the tuned MSE is neither smooth
# nor monotone in the period (see the README), then bisection between the longest feasible grid
# period and the next one.
name: paper-imu-usbl-surface-longest
scenario: ../../configs/scenarios/paper-surface.yaml
preset: as-run
filter: ../../configs/filters/paper-imu-usbl-surface.yaml
free:
  process_noise: {entries: all, bounds: [1.0e-8, 1.0e2]}
  measurement_scale: {entries: all, bounds: [1.0e-3, 1.0e4]}
# x, y and z: with x and y alone the optimiser traded the depth estimate away (nothing penalised
# it): the 10 s filter tuned that way had a depth MSE of 1.5 m², against 5e-10 m² configured.
objective: {kind: mse, weights: {x: 1, y: 1, z: 1}}
optimizer: {name: ipopt, max_iterations: 200, max_evaluations: 2000, relative_tolerance: 1.0e-6,
            stagnation: {iterations: 10, relative_improvement: 1.0e-5}}
# Parameters the objective barely depends on are reported (tuned.yaml). One start of the study's own
# per period, beside the best of the other periods' optima (the warm start above). The own start is
# the optimum this study answered before the stopping rule (at 37.5 s; training objective
# 0.0347557): from the paper's Q, re-tuned with the rule, 37.5 s ended in a poorer basin (0.151, the
# warm start won) and so did 5 s (horizontal upper bound 0.059 against 0.0037 before), and the
# answer's filter was 0.59 % +/- 0.61 % worse in X on the validation seeds (4 % better in Y).
screening: {elasticity_below: 1.0e-6}
starts: {count: 1}
start_values:
  "Q.ax": 6.54825517809567
  "Q.ay": 9.999998738791182e-09
  "Q.az": 2.3643637664718743e-06
  "Q.pitch": 1.462551756430398e-07
  "Q.roll": 1.1841465703231268e-07
  "Q.vpitch": 0.0002798123299520088
  "Q.vroll": 0.0002791806653977779
  "Q.vx": 1.9071109800140767e-08
  "Q.vy": 0.014759660638226665
  "Q.vyaw": 0.0002993356163808676
  "Q.vz": 1.7338341642533782e-08
  "Q.x": 1.899227144245244e-06
  "Q.y": 2.2530142772959464e-06
  "Q.yaw": 0.2758894471729639
  "Q.z": 9.57539751886887e-05
  "R.imu0.angular_velocity": 1.0099599815619564
  "R.imu0.linear_acceleration": 9999.9986585014
  "R.imu0.orientation": 0.849331732513393
  "R.pose0": 0.0010000139466990888
  "R.pose1": 10000.00014546628
  "R.pose2": 0.0054122762881822955
training_seeds: {first: 101, count: 4}
validation_seeds: {first: 1001, count: 200}
period_search: {target_horizontal_mse: 0.05, method: grid, candidates: [2, 5, 10, 15, 20, 30, 45, 64], refine: true, tolerance: 2}
