# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-adis16448.dvl-none.usbl-none.depth-bar30.surface_fix-none"
filter: "filter.yaml"
period: none
seeds:
  training: {first: 101, count: 4}
  validation: {first: 1001, count: 20}
optimizer:
  name: ipopt
  status: "Ipopt: optimal solution found"
  success: true
  converged: true
  iterations: 54
  evaluations: 315
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 29730.428705211456, converged: true, iterations: 54, evaluations: 315, status: "Ipopt: optimal solution found"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: 0.03969906538275382, at_first_optimum: 1.743313166324879e-08, frozen: false}
    "Q.roll": {at_start: -0.004705436460915906, at_first_optimum: -2.484105043105014e-08, frozen: false}
    "Q.pitch": {at_start: -0.002941004385419235, at_first_optimum: -8.832283229093269e-09, frozen: false}
    "Q.yaw": {at_start: -8.425266054917353e-06, at_first_optimum: -3.38858956537571e-09, frozen: false}
    "Q.vx": {at_start: -0.1601648072920905, at_first_optimum: 3.1236518720032324e-06, frozen: false}
    "Q.vy": {at_start: -0.47717529276001586, at_first_optimum: -1.448743755580759e-06, frozen: false}
    "Q.vz": {at_start: 0.17996906050157319, at_first_optimum: 6.69014665194498e-06, frozen: false}
    "Q.vroll": {at_start: 1.0580967951806284e-10, at_first_optimum: 1.4264200927060826e-15, frozen: true}
    "Q.vpitch": {at_start: 6.12363752834707e-11, at_first_optimum: -2.2195034935676296e-16, frozen: true}
    "Q.vyaw": {at_start: 3.9840207359625106e-12, at_first_optimum: 7.105571622973894e-17, frozen: true}
    "Q.ax": {at_start: -2.5213078841254816e-07, at_first_optimum: -2.087322734626748e-09, frozen: true}
    "Q.ay": {at_start: 7.989133149151431e-07, at_first_optimum: 3.280094725692909e-09, frozen: true}
    "Q.az": {at_start: 9.801028209476073e-08, at_first_optimum: 7.231623217333841e-09, frozen: true}
    "R.imu0.orientation": {at_start: 0.02151756417816005, at_first_optimum: 4.227923059675385e-07, frozen: false}
    "R.imu0.angular_velocity": {at_start: -2.2405465171813362e-10, at_first_optimum: -1.3147376702010692e-15, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -4.943604848220503e-07, at_first_optimum: -2.5947628559393696e-08, frozen: true}
    "R.pose0": {at_start: 0.4038091095009416, at_first_optimum: -8.768205130917567e-06, frozen: false}
objective:
  training_before: 87745.50447776874
  training_after: 29730.428705211456
validation_mse:
  configured: {x: 55225.68484410337, y: 54492.42155924878, z: 0.000546294620725951, roll: 9.645883246650429e-05, pitch: 9.694973604925956e-05, yaw: 0.006618127554864855}
  tuned: {x: 17451.240871587583, y: 20068.814856630055, z: 0.0016930344852995403, roll: 9.961357141683713e-05, pitch: 0.000100135059768733, yaw: 0.006621216091919386}
  tuned_ci95: {x: 8186.74880757313, y: 6043.559900856756, z: 0.0008245522576801454, roll: 8.893939095089078e-07, pitch: 1.183801130649596e-06, yaw: 0.002012749704237579}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [5771.2719378987895, 4341.975232089811, 9556.431480072428, 7064.376570279494, 10604.119229474267, 37113.59272289902, 14664.217819754936, 29096.41335463822, 9300.458426858722, 3941.473128317801, 64920.39414369025, 3924.563964694373, 24765.195585719342, 4009.9637432771124, 14668.793728691802, 11432.149396657933, 57012.35095118653, 5550.608481389329, 22039.302703196154, 9247.164830965248]
  y: [6050.77895812185, 11853.901493818592, 8892.249245528907, 11908.655151549892, 29222.431756903818, 13291.594207893047, 14840.014112266605, 18046.558791539286, 48834.43914914543, 30765.268156502047, 39372.54487014249, 5723.5287853749705, 14019.266977778176, 7196.003110331612, 4543.662168724021, 40482.277028430246, 23509.248775471675, 19832.647210196017, 20299.3801964219, 32691.84698646052]
values:
  "Q.ax": 7.947140700891217
  "Q.ay": 0.5195328813780048
  "Q.az": 0.4304433136913275
  "Q.pitch": 100.00000443086523
  "Q.roll": 18.34406975067415
  "Q.vpitch": 0.634309436823166
  "Q.vroll": 0.6343092426173799
  "Q.vx": 95.68309432315854
  "Q.vy": 99.37635806597248
  "Q.vyaw": 0.6343095725786907
  "Q.vz": 0.21643415850068318
  "Q.x": 0.0010000000073544667
  "Q.y": 0.0010000000073544667
  "Q.yaw": 0.6822070984787078
  "Q.z": 1.0464923286303074e-08
  "R.imu0.angular_velocity": 0.7963006795986927
  "R.imu0.linear_acceleration": 0.14528789381247584
  "R.imu0.orientation": 0.0010023875440355735
  "R.pose0": 93.02470581919913
