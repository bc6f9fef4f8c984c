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
  criterion: "navtune's first-order test (largest elasticity of a parameter free to move 8.77e-06 <= 0.001)"
  largest_elasticity:  # |d log J / d log theta| of a parameter free to move, at the tuned point
    {parameter: "R.pose0", value: 8.768205130917567e-06}
  at_bounds:  # held there by a gradient pointing out of the box: the bound or the model limits the fit
    "Q.pitch": {bound: upper, elasticity: -8.832283229093269e-09}
    "Q.vy": {bound: upper, elasticity: -1.448743755580759e-06}
    "R.imu0.orientation": {bound: lower, elasticity: 4.227923059675385e-07}
  iterations: 54
  evaluations: 316
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 29730.428705211456, converged: true, criterion: "navtune's first-order test (largest elasticity of a parameter free to move 8.77e-06 <= 0.001)", iterations: 54, evaluations: 316, status: "Ipopt: optimal solution found"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # flat: both below the threshold (the training data barely constrain it)
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.z": {at_start: 0.03969906538275382, at_first_optimum: 1.743313166324879e-08, flat: false}
    "Q.roll": {at_start: -0.004705436460915906, at_first_optimum: -2.484105043105014e-08, flat: false}
    "Q.pitch": {at_start: -0.002941004385419235, at_first_optimum: -8.832283229093269e-09, flat: false}
    "Q.yaw": {at_start: -8.425266054917353e-06, at_first_optimum: -3.38858956537571e-09, flat: false}
    "Q.vx": {at_start: -0.1601648072920905, at_first_optimum: 3.1236518720032324e-06, flat: false}
    "Q.vy": {at_start: -0.47717529276001586, at_first_optimum: -1.448743755580759e-06, flat: false}
    "Q.vz": {at_start: 0.17996906050157319, at_first_optimum: 6.69014665194498e-06, flat: false}
    "Q.vroll": {at_start: 1.0580967951806284e-10, at_first_optimum: 1.4264200927060826e-15, flat: true}
    "Q.vpitch": {at_start: 6.12363752834707e-11, at_first_optimum: -2.2195034935676296e-16, flat: true}
    "Q.vyaw": {at_start: 3.9840207359625106e-12, at_first_optimum: 7.105571622973894e-17, flat: true}
    "Q.ax": {at_start: -2.5213078841254816e-07, at_first_optimum: -2.087322734626748e-09, flat: true}
    "Q.ay": {at_start: 7.989133149151431e-07, at_first_optimum: 3.280094725692909e-09, flat: true}
    "Q.az": {at_start: 9.801028209476073e-08, at_first_optimum: 7.231623217333841e-09, flat: true}
    "R.imu0.orientation": {at_start: 0.02151756417816005, at_first_optimum: 4.227923059675385e-07, flat: false}
    "R.imu0.angular_velocity": {at_start: -2.2405465171813362e-10, at_first_optimum: -1.3147376702010692e-15, flat: true}
    "R.imu0.linear_acceleration": {at_start: -4.943604848220503e-07, at_first_optimum: -2.5947628559393696e-08, flat: true}
    "R.pose0": {at_start: 0.4038091095009416, at_first_optimum: -8.768205130917567e-06, flat: false}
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
consistency:  # the tuned filter on the validation seeds, pooled over them (docs/consistency.md)
  verdict: fail
  runs: 20
  lags: 5
  innovations: true
  inputs:
    "imu0.orientation":
      verdict: fail
      nis: {mean: 0.015310521776975401, dof_sum: 642900, updates: 214300, rejected: 0, band: [2.989638033458381, 3.0103796455470455], verdict: low}
      components:
        "roll": {samples: 214100, skipped: 200, mean_sigma: 4.7900210396510105e-06, mean_limit: 0.004235842050100097, mean: pass, rho: [-0.5004111004175239, 0.0013886085687290428, -0.0017615975096799308, 0.0030333786841747184, -0.002275537837928921], rho_limit: [0.004235624418038938, 0.004235426561006573, 0.004235228694730928, 0.004235030819210708, 0.0042348329344446154], ljung_box: 53622.71977990705, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "pitch": {samples: 214100, skipped: 200, mean_sigma: -1.8986700436621035e-05, mean_limit: 0.004235842050100097, mean: pass, rho: [-0.5006744511481012, 0.0009165550040962224, -0.0009019709458046196, 0.0029068856697316565, -0.0034412723816924363], rho_limit: [0.004235624418038938, 0.004235426561006573, 0.004235228694730928, 0.004235030819210708, 0.0042348329344446154], ljung_box: 53679.7133630942, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "yaw": {samples: 214100, skipped: 200, mean_sigma: 0.00021478493116674458, mean_limit: 0.004235842050100097, mean: pass, rho: [-0.5002699168796857, 0.0013190792382776954, 0.0010818920299433615, -0.0007895635380136863, 0.0029784446139017734], rho_limit: [0.004235624418038938, 0.004235426561006573, 0.004235228694730928, 0.004235030819210708, 0.0042348329344446154], ljung_box: 53590.96826968476, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.angular_velocity":
      verdict: fail
      nis: {mean: 0.3150445008576469, dof_sum: 642960, updates: 214320, rejected: 0, band: [2.9896385165379673, 3.0103791608181547], verdict: low}
      components:
        "vroll": {samples: 214120, skipped: 200, mean_sigma: 1.424111135639365e-07, mean_limit: 0.004235644219866231, mean: pass, rho: [-0.498420779141722, -0.0020763195185244817, 0.0010970234139806032, -0.0015794572935957716, -3.219361453217947e-05], rho_limit: [0.0042354266182967615, 0.00423522878898638, 0.004235030950434878, 0.004234833102640959, 0.004234635245603326], ljung_box: 53199.572677168864, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vpitch": {samples: 214120, skipped: 200, mean_sigma: 4.870551804302603e-07, mean_limit: 0.004235644219866231, mean: pass, rho: [-0.5022529036366649, 0.003428752645141175, -0.000949116988441599, -0.0017400291192552666, 0.0033444314845731396], rho_limit: [0.0042354266182967615, 0.00423522878898638, 0.004235030950434878, 0.004234833102640959, 0.004234635245603326], ljung_box: 54024.78406613079, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vyaw": {samples: 214120, skipped: 200, mean_sigma: -4.920085077960139e-07, mean_limit: 0.004235644219866231, mean: pass, rho: [-0.4761698117138246, 0.012710964022764136, 0.022444133899273803, 0.007184892339600408, 0.01961022072038989], rho_limit: [0.0042354266182967615, 0.00423522878898638, 0.004235030950434878, 0.004234833102640959, 0.004234635245603326], ljung_box: 48789.99558860239, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.linear_acceleration":
      verdict: fail
      nis: {mean: 7.6869878128848566, dof_sum: 642960, updates: 214320, rejected: 0, band: [2.9896385165379673, 3.0103791608181547], verdict: high}
      components:
        "ax": {samples: 214120, skipped: 200, mean_sigma: -7.814511810126034e-07, mean_limit: 0.004235644219866231, mean: pass, rho: [-0.500637999000504, 3.6858001897877886e-06, -0.0011803307702243687, 0.004244118844629489, -0.003887719372818445], rho_limit: [0.0042354266182967615, 0.00423522878898638, 0.004235030950434878, 0.004234833102640959, 0.004234635245603326], ljung_box: 53679.604612394054, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "ay": {samples: 214120, skipped: 200, mean_sigma: 3.075953778667215e-05, mean_limit: 0.004235644219866231, mean: pass, rho: [-0.5012306974924416, 0.002565755761753271, -0.0024155164312631362, 0.002226887899825904, -0.0018764926794273447], rho_limit: [0.0042354266182967615, 0.00423522878898638, 0.004235030950434878, 0.004234833102640959, 0.004234635245603326], ljung_box: 53803.844982420436, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "az": {samples: 214120, skipped: 200, mean_sigma: -1.7417379238169574e-05, mean_limit: 0.004235644219866231, mean: pass, rho: [-0.49883576223970677, -0.0009836103683106055, 8.243520163405528e-05, -0.002522368212194556, 0.004372022538932867], rho_limit: [0.0042354266182967615, 0.00423522878898638, 0.004235030950434878, 0.004234833102640959, 0.004234635245603326], ljung_box: 53292.14481370112, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "pose0":
      verdict: fail
      nis: {mean: 0.030418209237759654, dof_sum: 42880, updates: 42880, rejected: 0, band: [0.9866586975689422, 1.0134296559538156], verdict: low}
      components:
        "z": {samples: 42680, skipped: 200, mean_sigma: 0.057423571597679336, mean_limit: 0.009487152587312558, mean: high, rho: [0.6016598894216872, 0.6034321960463703, 0.6054697181254527, 0.6077245790706484, 0.6080786657041606], rho_limit: [0.009484707244320656, 0.00948248365801784, 0.009480259550174881, 0.00947803492042463, 0.0094758097683995], ljung_box: 78295.72391820735, ljung_box_limit: 11.070497693516351, whiteness: fail}
  nees:
    horizontal: {dof: 2, runs: 20, times: 4286, band: [1.2216519585403947, 2.967085357158556], inside: 0, below: 1, above: 0, verdict: low}
    pose: {dof: 6, runs: 20, times: 4286, band: [4.578632095000716, 7.61057013625759], inside: 0, below: 0, above: 1, verdict: high}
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
