# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f93f8ba3046f3e0e"
study: "configs/selection/default.yaml"
filter: "filter.yaml"
period: none
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 60
  evaluations: 407
objective:
  training_before: 2.750074475532631
  training_after: 1.9959784648374215
validation_mse:
  configured: {x: 1.7815570129016287, y: 1.2428774418940738, z: 0.0005042307571317598, roll: 2.4698650986376963e-05, pitch: 2.4827388671411073e-05, yaw: 2.4596280808873695e-05}
  tuned: {x: 1.314728436270856, y: 0.8065769238039406, z: 0.000203034375083033, roll: 2.489480082880018e-05, pitch: 2.5028711963818404e-05, yaw: 2.4790187693142273e-05}
  tuned_ci95: {x: 0.30036301388219055, y: 0.13911703695567332, z: 1.901676255803669e-05, roll: 2.221962899061908e-07, pitch: 2.9611193045134064e-07, yaw: 2.1583975663034844e-07}
values:
  "Q.ax": 0.2872649759355183
  "Q.ay": 0.23404164490974713
  "Q.az": 0.24905019196510564
  "Q.pitch": 0.8236835794065155
  "Q.roll": 0.4984721673648381
  "Q.vpitch": 0.24908608320602482
  "Q.vroll": 0.2490860835135026
  "Q.vx": 0.015183640035116358
  "Q.vy": 0.30590276911438913
  "Q.vyaw": 0.2490860819883812
  "Q.vz": 0.008818785155377653
  "Q.x": 0.056300670485800966
  "Q.y": 0.9546797319340952
  "Q.yaw": 0.38286369447278806
  "Q.z": 2.4748980425083308e-08
  "R.imu0.angular_velocity": 1.0595644046248947
  "R.imu0.linear_acceleration": 0.7681182037505273
  "R.imu0.orientation": 0.06653626279212625
  "R.pose0": 10.490564495554226
  "R.pose1": 42.21595379999166
