# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-usbl-surface-5s"
navtune_version: 0.1.0
input_hash: "fa244d6321115fea"
study: "tuning/studies/paper-imu-usbl-surface-5s.yaml"
filter: "filter.yaml"
period: 5
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 100
  evaluations: 491
objective:
  training_before: 2.359700775260861
  training_after: 0.0038804764061347416
validation_mse:
  configured: {x: 1.531123060161909, y: 1.083583475036465, z: 5.017768159979517e-10, roll: 9.645857505929385e-09, pitch: 9.694816529754947e-09, yaw: 9.604650913832627e-09}
  tuned: {x: 0.0019172644702482745, y: 0.0016029332234469627, z: 1.2952584376083955e-09, roll: 9.892499432320058e-09, pitch: 9.93754289011793e-09, yaw: 8.847670884298878e-08}
  tuned_ci95: {x: 0.00035291857159087004, y: 0.00015701454694693655, z: 3.0185333332608346e-13, roll: 8.831462321049477e-11, pitch: 1.1770621054438614e-10, yaw: 1.7635395751264484e-10}
values:
  "Q.ax": 83.46610910607441
  "Q.ay": 1.00013276319858e-08
  "Q.az": 0.5577802874289374
  "Q.pitch": 0.08211652048469036
  "Q.roll": 0.08956111113446152
  "Q.vpitch": 0.08794945569921976
  "Q.vroll": 0.08794945569916521
  "Q.vx": 1.6565823873162025e-08
  "Q.vy": 0.012383478369459296
  "Q.vyaw": 0.08804814771177827
  "Q.vz": 0.002163080021899992
  "Q.x": 3.9577671173007384e-07
  "Q.y": 3.60677779711096e-07
  "Q.yaw": 2.3870311548966945e-08
  "Q.z": 0.001281604896650564
  "R.imu0.angular_velocity": 0.08371128851214504
  "R.imu0.linear_acceleration": 9997.560872924589
  "R.imu0.orientation": 0.06274718780005843
  "R.pose0": 0.11750708348184614
  "R.pose1": 9997.082583513886
  "R.pose2": 2487.5827410893717
