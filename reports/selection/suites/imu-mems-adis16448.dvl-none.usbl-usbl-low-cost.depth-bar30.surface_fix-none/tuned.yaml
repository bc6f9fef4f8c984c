# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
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
  evaluations: 330
objective:
  training_before: 2.8390271660978117
  training_after: 2.778521978150539
validation_mse:
  configured: {x: 1.7918021687351096, y: 1.2425880258874449, z: 0.0005302619213206413, roll: 9.64586174237935e-05, pitch: 9.694978146369226e-05, yaw: 9.604642040676544e-05}
  tuned: {x: 1.763527953894433, y: 1.2031775989627538, z: 0.0004891761492991073, roll: 1.4743573515955615e-05, pitch: 3.096689265052427e-05, yaw: 9.574568873687097e-05}
  tuned_ci95: {x: 0.26752670799295974, y: 0.19521702365610244, z: 7.926910787285682e-05, roll: 6.50623310002492e-06, pitch: 5.520012803437093e-07, yaw: 5.5212353399622716e-05}
values:
  "Q.ax": 4.742953880473066e-05
  "Q.ay": 4.5598812031813394e-06
  "Q.az": 0.00317493783310763
  "Q.pitch": 0.4371831732201163
  "Q.roll": 0.002723757211761221
  "Q.vpitch": 0.0024880769168560365
  "Q.vroll": 0.002488075687420021
  "Q.vx": 1.0291969899178948
  "Q.vy": 0.4727728396499386
  "Q.vyaw": 0.0024880740151304453
  "Q.vz": 0.06026535027068132
  "Q.x": 0.16271337387899693
  "Q.y": 8.43369391662035e-08
  "Q.yaw": 0.0005266877521840406
  "Q.z": 1.000002100912332e-08
  "R.imu0.angular_velocity": 4.370968568822755
  "R.imu0.linear_acceleration": 9990.699075866207
  "R.imu0.orientation": 226.95065261540503
  "R.pose0": 3.0483962166693677
  "R.pose1": 3.608527160359223
