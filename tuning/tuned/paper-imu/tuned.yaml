# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper-imu"
navtune_version: 0.1.0
input_hash: "6787e3228b05cc11"
study: "tuning/studies/paper-imu.yaml"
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
  evaluations: 1400
objective:
  training_before: 2738.7751186401183
  training_after: 217.27072257182277
validation_mse:
  configured: {x: 478.9014125878563, y: 2260.017536429757, z: 5.381738763756425e-10, roll: 9.645857117608731e-09, pitch: 9.694816462519177e-09, yaw: 9.604652064701132e-09}
  tuned: {x: 55.50597544351179, y: 737.3893762058474, z: 7.049590683281562e-09, roll: 9.961388596629617e-09, pitch: 1.001331122419091e-08, yaw: 9.92033174809651e-09}
  tuned_ci95: {x: 3.770534838928963, y: 423.39842637879093, z: 8.77017646388931e-12, roll: 8.887988335307912e-11, pitch: 1.1855004362778056e-10, yaw: 8.62369869193419e-11}
values:
  "Q.ax": 99.99997831191605
  "Q.ay": 99.99984882442546
  "Q.az": 0.0009762247779589205
  "Q.pitch": 99.99812556019101
  "Q.roll": 99.99995177379576
  "Q.vpitch": 0.13370193470189562
  "Q.vroll": 0.13370193356701018
  "Q.vx": 1.000005484941264e-08
  "Q.vy": 100.00000000000004
  "Q.vyaw": 0.13370205952810754
  "Q.vz": 9.999999999999982e-09
  "Q.x": 0.0009999998742146873
  "Q.y": 0.0009999998742146873
  "Q.yaw": 0.4524450218897531
  "Q.z": 9.999999999999982e-09
  "R.imu0.angular_velocity": 1.2912850759882444
  "R.imu0.linear_acceleration": 39.66526895145168
  "R.imu0.orientation": 0.0010000000000000002
  "R.pose0": 0.0010000000000000002
