# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-surface-30s"
navtune_version: 0.1.0
input_hash: "6ae7c85e4f6e83c9"
study: "tuning/studies/paper-imu-surface-30s.yaml"
filter: "filter.yaml"
period: 30
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 100
  evaluations: 209
objective:
  training_before: 52.007889123822835
  training_after: 7.18208820616995
validation_mse:
  configured: {x: 33.18156815191504, y: 19.25090240888783, z: 4.884332760495141e-10, roll: 9.64585711865188e-09, pitch: 9.694816462814668e-09, yaw: 9.604652064706948e-09}
  tuned: {x: 2.3482992848002526, y: 5.5706365858496705, z: 1.2534282625953822e-11, roll: 9.651117623052029e-09, pitch: 9.673174924026572e-09, yaw: 9.58216949616418e-09}
  tuned_ci95: {x: 0.16758583642858335, y: 0.5698914557449326, z: 6.055147464422224e-14, roll: 8.634121790660738e-11, pitch: 1.1474030896562833e-10, yaw: 8.384162022600122e-11}
values:
  "Q.ax": 0.27048680576519174
  "Q.ay": 0.27389026201414624
  "Q.az": 0.2738562740145069
  "Q.pitch": 0.27134543497977026
  "Q.roll": 0.29593104874237497
  "Q.vpitch": 0.2738542717694825
  "Q.vroll": 0.2738542717694873
  "Q.vx": 8.029867614053458e-07
  "Q.vy": 100.00000000000004
  "Q.vyaw": 0.27385427106538285
  "Q.vz": 0.004095605536235058
  "Q.x": 0.3913501363542052
  "Q.y": 0.0005320683283118726
  "Q.yaw": 0.2704812707633366
  "Q.z": 0.00016005791172035561
  "R.imu0.angular_velocity": 1.0288234459027945
  "R.imu0.linear_acceleration": 0.2134411350849515
  "R.imu0.orientation": 0.9691930293092021
  "R.pose0": 0.0010000000000000002
  "R.pose1": 9.493344080658002
