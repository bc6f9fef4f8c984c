# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-dvl"
navtune_version: 0.1.0
input_hash: "8295e8148e226080"
study: "tuning/studies/paper-imu-dvl.yaml"
filter: "filter.yaml"
period: none
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 100
  evaluations: 576
objective:
  training_before: 0.2837459653899803
  training_after: 0.1375723203923644
validation_mse:
  configured: {x: 0.1268746520807421, y: 0.30127210271768323, z: 0.0017146469919136185, roll: 9.64585140958351e-09, pitch: 9.694825103114016e-09, yaw: 9.604640709181047e-09}
  tuned: {x: 0.042561086784450954, y: 0.2669588396014694, z: 1.1793370584973132e-09, roll: 9.961241791626305e-09, pitch: 4.3085996262304005e-10, yaw: 9.916833711419311e-09}
  tuned_ci95: {x: 0.02541049378106653, y: 0.19676944828686882, z: 6.643537177358348e-13, roll: 8.88764480748424e-11, pitch: 9.985368767001871e-12, yaw: 8.62073896426801e-11}
values:
  "Q.ax": 1.5683407136950417e-05
  "Q.ay": 95.26776896595328
  "Q.az": 0.016753159960723078
  "Q.pitch": 1.7481668957783598e-07
  "Q.roll": 3.7862245288289507
  "Q.vpitch": 8.087261543865253e-07
  "Q.vroll": 0.0011987578362533298
  "Q.vx": 1.02639577513589e-08
  "Q.vy": 6.043444557770067
  "Q.vyaw": 0.0364646351129938
  "Q.vz": 3.6284057925227196e-05
  "Q.x": 0.0009999999811395556
  "Q.y": 0.0009999999811395556
  "Q.yaw": 0.149580117515002
  "Q.z": 1.3590373787147555e-08
  "R.imu0.angular_velocity": 1.8251150717963889
  "R.imu0.linear_acceleration": 0.017485576325008998
  "R.imu0.orientation": 0.005564403611543264
  "R.pose0": 0.001000107642523337
  "R.twist0": 9998.949889395648
