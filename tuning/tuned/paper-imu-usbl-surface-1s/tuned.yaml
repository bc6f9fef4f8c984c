# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-usbl-surface-1s"
navtune_version: 0.1.0
input_hash: "fa0aab41fb9812fa"
study: "tuning/studies/paper-imu-usbl-surface-1s.yaml"
filter: "filter.yaml"
period: 1
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 100
  evaluations: 624
objective:
  training_before: 0.015879026707224908
  training_after: 0.004110150623280245
validation_mse:
  configured: {x: 0.008056828498940658, y: 0.008339190668646749, z: 4.806097428010907e-10, roll: 9.645857155369189e-09, pitch: 9.694816403300374e-09, yaw: 9.604653041869164e-09}
  tuned: {x: 0.0017886252146856543, y: 0.0024231926410175388, z: 3.800080071591935e-11, roll: 9.952747621317337e-09, pitch: 9.999250523387952e-09, yaw: 9.86521872440637e-09}
  tuned_ci95: {x: 0.0001258474212754157, y: 9.325671703767922e-05, z: 9.113127944519969e-14, roll: 8.880893180815335e-11, pitch: 1.1839365568891074e-10, yaw: 8.584524444754634e-11}
values:
  "Q.ax": 1.3973235113145027e-06
  "Q.ay": 0.1776021306995839
  "Q.az": 2.371833457043566
  "Q.pitch": 2.13432055468973
  "Q.roll": 3.443325947502052
  "Q.vpitch": 2.37183649612854
  "Q.vroll": 2.371836496165447
  "Q.vx": 1.8925153425214746e-08
  "Q.vy": 0.09162133477523995
  "Q.vyaw": 2.371836628300928
  "Q.vz": 0.5558450770917545
  "Q.x": 0.00020236417917398835
  "Q.y": 0.0009434782154163986
  "Q.yaw": 0.5347276731588357
  "Q.z": 0.000997121856067743
  "R.imu0.angular_velocity": 0.5023299934469608
  "R.imu0.linear_acceleration": 0.1210472094508516
  "R.imu0.orientation": 0.29987928496471267
  "R.pose0": 0.4230950724387551
  "R.pose1": 9992.09322828806
  "R.pose2": 22.50906798856676
