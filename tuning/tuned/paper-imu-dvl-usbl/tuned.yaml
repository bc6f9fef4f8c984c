# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-dvl-usbl"
navtune_version: 0.1.0
input_hash: "646fb642b1462ed8"
study: "tuning/studies/paper-imu-dvl-usbl.yaml"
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
  evaluations: 785
objective:
  training_before: 0.15935626251959772
  training_after: 0.08267702964782733
validation_mse:
  configured: {x: 0.4870703308426064, y: 0.29984482428349424, z: 0.0017146487520006207, roll: 9.645852304287079e-09, pitch: 9.694823025096833e-09, yaw: 9.604631720015894e-09}
  tuned: {x: 0.04379873534361847, y: 0.10342267606939126, z: 2.5390008736391964e-09, roll: 9.961356917784408e-09, pitch: 9.594130763857507e-10, yaw: 9.919450178977665e-09}
  tuned_ci95: {x: 0.026939262715819225, y: 0.05057872586287695, z: 8.624528095019717e-12, roll: 8.887804438085376e-11, pitch: 1.3603053607807109e-11, yaw: 8.622599128697371e-11}
values:
  "Q.ax": 9.211354297168532e-06
  "Q.ay": 16.820977006396262
  "Q.az": 0.01269575728524502
  "Q.pitch": 1.6045199909208978e-07
  "Q.roll": 3.1691997546335275
  "Q.vpitch": 1.7422020083631028e-06
  "Q.vroll": 0.0011825358929755945
  "Q.vx": 1.0013637989349188e-08
  "Q.vy": 8.549061316700229
  "Q.vyaw": 0.024676586278588958
  "Q.vz": 1.651938970403193e-05
  "Q.x": 2.583109745791925e-08
  "Q.y": 0.5194529869009258
  "Q.yaw": 0.0918822291398282
  "Q.z": 1.3582790221366682e-08
  "R.imu0.angular_velocity": 1.9977608067405521
  "R.imu0.linear_acceleration": 0.004028847615220273
  "R.imu0.orientation": 0.0010000021366392516
  "R.pose0": 0.0010074923004849779
  "R.pose1": 9989.422198811028
  "R.twist0": 519.459376413093
