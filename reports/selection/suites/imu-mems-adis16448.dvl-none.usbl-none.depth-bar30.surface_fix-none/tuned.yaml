# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none"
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
  evaluations: 326
objective:
  training_before: 86816.34900909607
  training_after: 30133.263638393408
validation_mse:
  configured: {x: 55662.37924716156, y: 53509.801985245416, z: 0.0005462946207412938, roll: 9.645883246692632e-05, pitch: 9.694973604924977e-05, yaw: 9.604642039458135e-05}
  tuned: {x: 17421.807151690788, y: 19281.42622913181, z: 0.0016694704692117215, roll: 9.961139675955687e-05, pitch: 0.00010013411035011018, yaw: 9.898411735757384e-05}
  tuned_ci95: {x: 8204.644385779, y: 5523.535106269149, z: 0.0008112648533548547, roll: 8.893759284860193e-07, pitch: 1.183790604106471e-06, yaw: 8.634146082383034e-07}
values:
  "Q.ax": 0.3993984374122584
  "Q.ay": 5.672180153923045
  "Q.az": 1.0000185556021758e-08
  "Q.pitch": 1.1823292321851049
  "Q.roll": 0.5041098193264627
  "Q.vpitch": 0.00013434121298573694
  "Q.vroll": 0.00013368396846781338
  "Q.vx": 27.850273262526258
  "Q.vy": 26.46710599381855
  "Q.vyaw": 0.00013371190947492151
  "Q.vz": 0.05893338030981847
  "Q.x": 0.000999999917540313
  "Q.y": 0.000999999917540313
  "Q.yaw": 0.005072935265849325
  "Q.z": 2.0236973228888528e-08
  "R.imu0.angular_velocity": 8.240913743299618
  "R.imu0.linear_acceleration": 0.0014228180019686732
  "R.imu0.orientation": 0.0011310204445172851
  "R.pose0": 24.961089716771596
