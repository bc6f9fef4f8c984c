# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu-usbl-surface-10s"
navtune_version: 0.1.0
input_hash: "38caf7c27cf0d478"
study: "tuning/studies/paper-imu-usbl-surface-10s.yaml"
filter: "filter.yaml"
period: 10
seeds:
  training: [101, 102, 103, 104]
  validation: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019, 1020]
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  iterations: 100
  evaluations: 492
objective:
  training_before: 2.5623008801797686
  training_after: 0.0064479808696452515
validation_mse:
  configured: {x: 1.6641076893756672, y: 1.1656763043874894, z: 4.977042363412274e-10, roll: 9.645857520244197e-09, pitch: 9.694816604446476e-09, yaw: 9.604651853243999e-09}
  tuned: {x: 0.003684211770494779, y: 0.003321837381536006, z: 1.4684143366968745, roll: 3.6832090253057853e-09, pitch: 2.472476313646122e-09, yaw: 1.9673527760229316e-09}
  tuned_ci95: {x: 0.00040649661794678766, y: 0.0004323676367758309, z: 1.3728051839952782e-06, roll: 4.144324920016744e-11, pitch: 4.1447452816061223e-11, yaw: 2.654895511660679e-11}
values:
  "Q.ax": 0.627750768672063
  "Q.ay": 1.0002084886369423e-08
  "Q.az": 4.1973983866343704e-08
  "Q.pitch": 4.156865155905948e-06
  "Q.roll": 0.018778585730414445
  "Q.vpitch": 1.547987963452148e-05
  "Q.vroll": 1.5512309890884326e-05
  "Q.vx": 8.909437915623353e-07
  "Q.vy": 0.014315118058218715
  "Q.vyaw": 0.00046976364720205925
  "Q.vz": 8.461537532895735e-08
  "Q.x": 5.289046640734915e-05
  "Q.y": 2.2977409458267385e-05
  "Q.yaw": 0.004426741225771108
  "Q.z": 5.501690025385152e-07
  "R.imu0.angular_velocity": 1.694544067753236
  "R.imu0.linear_acceleration": 9997.018873739584
  "R.imu0.orientation": 5.9398429403789725
  "R.pose0": 10.91543127278271
  "R.pose1": 9993.004269108527
  "R.pose2": 2037.141118628784
