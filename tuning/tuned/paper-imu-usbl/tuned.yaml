# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-usbl"
navtune_version: 0.1.0
input_hash: "8f94f16757c183f6"
study: "tuning/studies/paper-imu-usbl.yaml"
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
  evaluations: 391
objective:
  training_before: 2.7474015898453494
  training_after: 0.506316243718551
validation_mse:
  configured: {x: 1.7835623607531919, y: 1.2458037923013947, z: 4.952449239102869e-10, roll: 9.645857360563172e-09, pitch: 9.694816559558812e-09, yaw: 9.604652596047176e-09}
  tuned: {x: 0.32692343587618006, y: 0.3876359203110323, z: 8.80718190542282e-09, roll: 9.960672734479211e-09, pitch: 1.6272898578676025e-09, yaw: 9.920045144264663e-09}
  tuned_ci95: {x: 0.07886286678251446, y: 0.10326090421304844, z: 4.336621706283771e-12, roll: 8.887400342711647e-11, pitch: 1.6298399632929684e-11, yaw: 8.623494828072009e-11}
values:
  "Q.ax": 0.2439749856292936
  "Q.ay": 0.132167654004051
  "Q.az": 0.13094347721715038
  "Q.pitch": 5.573097576895527e-07
  "Q.roll": 0.1409126482161254
  "Q.vpitch": 0.13294392975580974
  "Q.vroll": 0.1329440944362288
  "Q.vx": 1.0003542256722153e-08
  "Q.vy": 91.85897036585605
  "Q.vyaw": 0.13294403344175823
  "Q.vz": 3.289399205025949e-07
  "Q.x": 5.224286841539145e-08
  "Q.y": 1.2429228088695088e-07
  "Q.yaw": 0.19971569259685779
  "Q.z": 3.0221484267423035e-05
  "R.imu0.angular_velocity": 1.3438445114216406
  "R.imu0.linear_acceleration": 0.001000383183263908
  "R.imu0.orientation": 0.0010167556952953695
  "R.pose0": 0.0010000040515824359
  "R.pose1": 9999.960367628637
