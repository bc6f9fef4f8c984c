# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-xsens-mti.dvl-none.usbl-none.depth-bar30.surface_fix-none"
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
  iterations: 49
  evaluations: 193
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 7050.052846799337, converged: true, iterations: 49, evaluations: 193, status: "Ipopt: optimal solution found"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.07929113718432915, at_first_optimum: 6.922616561483927e-05, frozen: false}
    "Q.roll": {at_start: -0.0004214034231138587, at_first_optimum: 3.493240404056079e-08, frozen: false}
    "Q.pitch": {at_start: -0.0002533005258071801, at_first_optimum: -1.2891373554658218e-08, frozen: false}
    "Q.yaw": {at_start: -1.814171882576811e-07, at_first_optimum: -1.2100490796197658e-09, frozen: true}
    "Q.vx": {at_start: 0.1574615696152775, at_first_optimum: -8.85780796927486e-05, frozen: false}
    "Q.vy": {at_start: 0.5953594587552994, at_first_optimum: 6.457695975444587e-08, frozen: false}
    "Q.vz": {at_start: -0.059814162644392904, at_first_optimum: 1.8389479691078955e-05, frozen: false}
    "Q.vroll": {at_start: 1.5014538255868442e-11, at_first_optimum: -1.2450575539764526e-15, frozen: true}
    "Q.vpitch": {at_start: 7.674014784670668e-14, at_first_optimum: -1.8232785498596888e-17, frozen: true}
    "Q.vyaw": {at_start: 8.944425487326753e-14, at_first_optimum: -2.1354062571298404e-17, frozen: true}
    "Q.ax": {at_start: -2.8053490359591907e-08, at_first_optimum: -4.2522717462400006e-08, frozen: true}
    "Q.ay": {at_start: 2.0515680843075097e-08, at_first_optimum: 5.998351618022745e-05, frozen: false}
    "Q.az": {at_start: 4.122875774194115e-09, at_first_optimum: 8.763888312124107e-08, frozen: true}
    "R.imu0.orientation": {at_start: -0.00022951326562654743, at_first_optimum: -2.079328978320957e-08, frozen: false}
    "R.imu0.angular_velocity": {at_start: -2.925452193006578e-12, at_first_optimum: 1.4866265447984323e-15, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -8.887233423608918e-08, at_first_optimum: -6.0050842588863796e-05, frozen: false}
    "R.pose0": {at_start: -0.6128113552135799, at_first_optimum: 8.955014984795186e-07, frozen: false}
objective:
  training_before: 40438.725683126046
  training_after: 7050.052846799337
validation_mse:
  configured: {x: 13365.986387001572, y: 15751.216500752265, z: 0.0005052203727635614, roll: 2.4698654700469005e-05, pitch: 2.4827385334673276e-05, yaw: 0.0004009090187045433}
  tuned: {x: 5893.245868291311, y: 8698.521468225279, z: 0.0010121415656285672, roll: 2.490221780007764e-05, pitch: 2.503377263878225e-05, yaw: 0.00040111156193626933}
  tuned_ci95: {x: 2088.549048749492, y: 3351.928215565683, z: 3.4047164927117917e-05, roll: 2.2225743852070877e-07, pitch: 2.961681181087903e-07, yaw: 0.00011387115766315583}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [13009.965533579672, 1853.039866486355, 8181.348248731656, 2996.9977900180506, 665.1619500082053, 3861.361243662309, 12106.488369990466, 4302.815465630353, 1748.53497839802, 14000.18022946274, 14066.932093356498, 1177.6228560814009, 2107.8045065455262, 6801.491417934442, 6342.372821663563, 7382.364672445955, 8655.791300255501, 3175.9950371742757, 3184.039865376462, 2244.6091190247803]
  y: [25182.593160223005, 7769.694025291564, 1937.5524336707995, 6118.4724636731125, 3971.119632804117, 12793.907925001822, 10340.690670001444, 9261.276223391642, 6920.4960733340085, 28167.530521077584, 8216.419987813148, 1402.4443446606217, 1437.0121571810184, 9280.648946278878, 5173.3782832815305, 4197.842534428903, 11750.59374005554, 5921.019918126246, 12708.210976767516, 1419.52534744306]
values:
  "Q.ax": 0.09997037931932877
  "Q.ay": 0.014072449328151682
  "Q.az": 0.09815707370857095
  "Q.pitch": 40.050216921668486
  "Q.roll": 0.07242591706214337
  "Q.vpitch": 0.09959964694873266
  "Q.vroll": 0.09959965230577691
  "Q.vx": 44.72426282792209
  "Q.vy": 1.2448592161806416e-05
  "Q.vyaw": 0.09959965102903476
  "Q.vz": 0.03798791981827925
  "Q.x": 0.0009999999887509844
  "Q.y": 0.0009999999887509844
  "Q.yaw": 0.10164267134632753
  "Q.z": 8.372880870925798
  "R.imu0.angular_velocity": 1.3995866987815293
  "R.imu0.linear_acceleration": 18.78039830278907
  "R.imu0.orientation": 0.0010116708862275498
  "R.pose0": 0.004204843770109355
