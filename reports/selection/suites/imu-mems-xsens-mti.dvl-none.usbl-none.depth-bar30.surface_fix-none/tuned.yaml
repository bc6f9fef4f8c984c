# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none"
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
  evaluations: 182
objective:
  training_before: 40148.50518076448
  training_after: 982.4819531060887
validation_mse:
  configured: {x: 13273.609394798823, y: 15780.837453702552, z: 0.0005052203727635878, roll: 2.4698654700469798e-05, pitch: 2.48273853346732e-05, yaw: 2.4596280807777936e-05}
  tuned: {x: 1155.845979558008, y: 1254.8115962440356, z: 0.0010072385433601838, roll: 9.270399519485102e-06, pitch: 2.5033750914160712e-05, yaw: 2.464284079444728e-05}
  tuned_ci95: {x: 399.3340880205101, y: 522.2041562641211, z: 3.190046402952643e-05, roll: 1.0473557150192484e-07, pitch: 2.9616787693384923e-07, yaw: 2.1478341693091377e-07}
values:
  "Q.ax": 1.0234299587955291e-08
  "Q.ay": 1.0113548309378748e-08
  "Q.az": 0.005015680021016658
  "Q.pitch": 38.73057590570661
  "Q.roll": 1.1540273655518378e-05
  "Q.vpitch": 0.00437743975718078
  "Q.vroll": 0.004377706136720542
  "Q.vx": 66.67636731353336
  "Q.vy": 1.1733267504414649e-05
  "Q.vyaw": 0.00437760404131107
  "Q.vz": 0.11365339043941758
  "Q.x": 0.0009999999567196103
  "Q.y": 0.0009999999567196103
  "Q.yaw": 0.005608045023881393
  "Q.z": 23.344745478863597
  "R.imu0.angular_velocity": 5.362627707471143
  "R.imu0.linear_acceleration": 9924.434225860257
  "R.imu0.orientation": 0.01440072752799653
  "R.pose0": 0.003432172609795292
