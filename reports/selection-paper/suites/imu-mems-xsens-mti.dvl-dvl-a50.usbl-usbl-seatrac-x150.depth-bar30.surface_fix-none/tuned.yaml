# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
filter: "filter.yaml"
period: none
seeds:
  training: {first: 101, count: 4}
  validation: {first: 1001, count: 20}
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  converged: false
  iterations: 60
  evaluations: 427
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 0.1412053010660478, converged: false, iterations: 60, evaluations: 427, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0.011809000375025129, at_first_optimum: -5.423226469452023e-07, frozen: false}
    "Q.y": {at_start: 0.03220323088481131, at_first_optimum: 4.24027025904681e-05, frozen: false}
    "Q.z": {at_start: 2.3942144984767033e-05, at_first_optimum: 0.00047868711068290776, frozen: false}
    "Q.roll": {at_start: -1.478451822030744e-06, at_first_optimum: 0.00994371612395281, frozen: false}
    "Q.pitch": {at_start: 2.889010615197964e-06, at_first_optimum: -0.013107880386232524, frozen: false}
    "Q.yaw": {at_start: 8.481998719614554e-07, at_first_optimum: -0.049628266591553394, frozen: false}
    "Q.vx": {at_start: 0.18830123530278675, at_first_optimum: 0.003437411169908146, frozen: false}
    "Q.vy": {at_start: 0.1275450240836512, at_first_optimum: -0.04321161103155154, frozen: false}
    "Q.vz": {at_start: -0.00034773174336196367, at_first_optimum: -0.004153063778041619, frozen: false}
    "Q.vroll": {at_start: -5.617603554113356e-11, at_first_optimum: 4.784335562959228e-05, frozen: false}
    "Q.vpitch": {at_start: -8.277940661277715e-11, at_first_optimum: 4.973426348000555e-05, frozen: false}
    "Q.vyaw": {at_start: -3.2982908044398007e-10, at_first_optimum: -0.0002493593207423222, frozen: false}
    "Q.ax": {at_start: -6.937366790365426e-08, at_first_optimum: -5.019502083202332e-05, frozen: false}
    "Q.ay": {at_start: -2.8125798568150734e-09, at_first_optimum: -0.0007452232837326249, frozen: false}
    "Q.az": {at_start: 7.926657143930457e-11, at_first_optimum: 0.00016079364215542213, frozen: false}
    "R.imu0.orientation": {at_start: -9.121473695329789e-07, at_first_optimum: 0.04754177882628414, frozen: false}
    "R.imu0.angular_velocity": {at_start: 4.681175598063702e-10, at_first_optimum: 0.0001259043486204688, frozen: false}
    "R.imu0.linear_acceleration": {at_start: 9.348610337615343e-08, at_first_optimum: 0.0005039554011473273, frozen: false}
    "R.pose0": {at_start: 0.0007462163145561048, at_first_optimum: -0.003265477436355944, frozen: false}
    "R.twist0": {at_start: 0.0009546284946744597, at_first_optimum: 0.00566659692626399, frozen: false}
    "R.pose1": {at_start: -0.3612369091592693, at_first_optimum: 0.04641297201622494, frozen: false}
objective:
  training_before: 0.38799810588297445
  training_after: 0.1412053010660478
validation_mse:
  configured: {x: 0.26004660794964274, y: 0.2990251893243604, z: 0.0001905547698668564, roll: 2.4698650977369926e-05, pitch: 2.4827389436051747e-05, yaw: 0.0004009090186311903}
  tuned: {x: 0.1123642174787125, y: 0.1558654472547787, z: 0.00013321959412901043, roll: 0.0008026050621531231, pitch: 0.00025508736361233385, yaw: 0.0024431795409565063}
  tuned_ci95: {x: 0.04785291114765568, y: 0.0659914419510771, z: 3.8960426636698923e-05, roll: 0.00046211206129042774, pitch: 0.00013694486689195835, yaw: 0.0014720510076689018}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.06218734840278413, 0.056645516614512635, 0.016454384820339597, 0.15665622007729293, 0.12846748788919132, 0.15300331241050052, 0.3197350412853311, 0.01977222687081809, 0.33364804597876924, 0.017950255432169642, 0.20554623927142823, 0.06947822537687184, 0.05891819240243031, 0.0913107498066638, 0.00758267305862091, 0.12360898861488273, 0.02532053210704715, 0.011770490043525943, 0.2792624260701308, 0.1099659930409391]
  y: [0.05391870990321663, 0.24722343766117527, 0.03691339580741698, 0.10294132081771995, 0.4158937093788971, 0.2436357805614512, 0.0712053550585738, 0.16853939126813944, 0.48154137616189807, 0.07363075696052042, 0.06716514587056602, 0.13192965430443612, 0.03494724507175944, 0.41577825109164174, 0.10100837739972623, 0.25168603902981046, 0.009125110788267669, 0.06393843511571332, 0.08077594338876007, 0.06551150945588416]
values:
  "Q.ax": 2.3984636537126488e-05
  "Q.ay": 2.5999237444350436e-05
  "Q.az": 2.286026616894374e-05
  "Q.pitch": 2.8222170309203885e-05
  "Q.roll": 1.966723929114462e-05
  "Q.vpitch": 2.2896477014612203e-05
  "Q.vroll": 2.2812801933815988e-05
  "Q.vx": 0.0005227314450409257
  "Q.vy": 0.001301047658074746
  "Q.vyaw": 2.3435409846259668e-05
  "Q.vz": 1.5588305756491134e-05
  "Q.x": 1.0020557043723565e-08
  "Q.y": 1.3709824423516177e-07
  "Q.yaw": 1.0152059223831845e-05
  "Q.z": 0.00010039585583649895
  "R.imu0.angular_velocity": 17.9406579134157
  "R.imu0.linear_acceleration": 14.48827618882974
  "R.imu0.orientation": 2670.436631755031
  "R.pose0": 1.5402316485827225
  "R.pose1": 0.2308886396931104
  "R.twist0": 0.05217353689268014
