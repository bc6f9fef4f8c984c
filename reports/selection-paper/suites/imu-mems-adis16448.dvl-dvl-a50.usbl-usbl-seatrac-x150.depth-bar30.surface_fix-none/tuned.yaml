# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-seatrac-x150.depth-bar30.surface_fix-none"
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
  evaluations: 367
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 0.38159093943538597, converged: false, iterations: 60, evaluations: 367, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -0.017355469914271913, at_first_optimum: 6.310837335509266e-07, frozen: false}
    "Q.y": {at_start: -0.0064885250446392265, at_first_optimum: 0.0005698370324447509, frozen: false}
    "Q.z": {at_start: -0.0001370985273073562, at_first_optimum: 0.00265977971499127, frozen: false}
    "Q.roll": {at_start: -9.594688048367e-06, at_first_optimum: -0.015879623632390635, frozen: false}
    "Q.pitch": {at_start: 1.5286265165899477e-05, at_first_optimum: 0.003656560304286993, frozen: false}
    "Q.yaw": {at_start: 7.53686888748862e-06, at_first_optimum: 0.00421024411095753, frozen: false}
    "Q.vx": {at_start: 0.0902034767282336, at_first_optimum: 0.00011244578150556026, frozen: false}
    "Q.vy": {at_start: -0.03423044315741064, at_first_optimum: 0.0037658429377809307, frozen: false}
    "Q.vz": {at_start: -0.0007139173332544622, at_first_optimum: -0.00025680179551515226, frozen: false}
    "Q.vroll": {at_start: -2.1022647300856714e-09, at_first_optimum: -3.5795954540544376e-07, frozen: true}
    "Q.vpitch": {at_start: 4.386667707734378e-10, at_first_optimum: 6.056576468086162e-08, frozen: true}
    "Q.vyaw": {at_start: -9.1246000510169e-09, at_first_optimum: -1.3928277905427622e-06, frozen: false}
    "Q.ax": {at_start: -1.715687171470824e-06, at_first_optimum: -0.0001502524165448741, frozen: false}
    "Q.ay": {at_start: -1.2294464723888805e-06, at_first_optimum: -0.00013981585014735125, frozen: false}
    "Q.az": {at_start: 3.5602626430643357e-09, at_first_optimum: -5.5192295617702685e-06, frozen: false}
    "R.imu0.orientation": {at_start: -2.9150603230695918e-05, at_first_optimum: -0.056469362870250235, frozen: false}
    "R.imu0.angular_velocity": {at_start: 1.078858617666476e-08, at_first_optimum: 1.8690164096833904e-06, frozen: false}
    "R.imu0.linear_acceleration": {at_start: 2.9869371399981926e-06, at_first_optimum: 0.00029747445883572825, frozen: false}
    "R.pose0": {at_start: 0.0007612799112052487, at_first_optimum: -0.00017215530326614842, frozen: false}
    "R.twist0": {at_start: -0.00045535489861319383, at_first_optimum: 0.0012085124903728377, frozen: false}
    "R.pose1": {at_start: -0.031568068854101426, at_first_optimum: 0.05659197398079889, frozen: false}
objective:
  training_before: 0.6257896101050164
  training_after: 0.38159093943538597
validation_mse:
  configured: {x: 0.4010131501987312, y: 0.5957784569898699, z: 0.0001927038251422049, roll: 9.645861196313189e-05, pitch: 9.69498161643749e-05, yaw: 0.006618127533706749}
  tuned: {x: 0.3053324035614905, y: 0.40550284158810024, z: 0.0011431429823587766, roll: 0.001915958503657517, pitch: 0.0014473139040033747, yaw: 0.010641681521055641}
  tuned_ci95: {x: 0.14905258187722423, y: 0.1669387399398418, z: 1.451143194724139e-05, roll: 0.0008606047249232243, pitch: 0.0005403184225433605, yaw: 0.00616018728650685}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.0652166105474991, 0.39288442913302973, 0.15576490468253126, 0.235689162411521, 0.22101083026856919, 0.207703845880919, 0.8945659250891792, 0.02317690671568663, 0.32766378844877936, 0.12608910951238392, 0.308416041405683, 0.23480537781303482, 0.07880599233400751, 0.3190929442991181, 0.10908560917749671, 0.7517642447169851, 0.07250557235255822, 0.08294416249904736, 1.2815145047288021, 0.2179481092129791]
  y: [0.09004382212290873, 0.45596967145938894, 0.12638078105203793, 0.3980706763664416, 1.3558401760334644, 0.5355553336619795, 0.10552587451411621, 0.25506317988199095, 1.0456526764944225, 0.4710113946623592, 0.2472932808264685, 0.20492296816524577, 0.20515852585887878, 1.0325478640219468, 0.33796289338003555, 0.5623481720510438, 0.059638584132052634, 0.24677125155815594, 0.2937114789706106, 0.08058822654845559]
values:
  "Q.ax": 0.003819599535628291
  "Q.ay": 0.007804700435172721
  "Q.az": 0.005730055374036768
  "Q.pitch": 0.000686201312047518
  "Q.roll": 4.130511947864484
  "Q.vpitch": 0.005727015097298193
  "Q.vroll": 0.005783608326257647
  "Q.vx": 0.01892767345321947
  "Q.vy": 0.00415611771930974
  "Q.vyaw": 0.005845420255682587
  "Q.vz": 0.3179441858909642
  "Q.x": 1.639037331932516e-05
  "Q.y": 1.0003904041832941e-05
  "Q.yaw": 0.00017970550524770118
  "Q.z": 0.000705509000149003
  "R.imu0.angular_velocity": 2.726288524034516
  "R.imu0.linear_acceleration": 2.861083115440803
  "R.imu0.orientation": 5151.434740499147
  "R.pose0": 0.0017769571579364836
  "R.pose1": 0.26047727731013776
  "R.twist0": 0.37713224852433197
