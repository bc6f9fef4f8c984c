# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-xsens-mti.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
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
  evaluations: 230
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 0.3100329816313845, converged: false, iterations: 60, evaluations: 230, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0.016014406327237895, at_first_optimum: -2.952376977046941e-10, frozen: false}
    "Q.y": {at_start: 0.05054063651908617, at_first_optimum: 2.8453391686500888e-06, frozen: false}
    "Q.z": {at_start: 6.975833491229788e-05, at_first_optimum: 0.0013739460251932572, frozen: false}
    "Q.roll": {at_start: -1.0869581010804557e-06, at_first_optimum: -0.0010499546304480402, frozen: false}
    "Q.pitch": {at_start: 3.051654802272277e-07, at_first_optimum: 0.002255381961373792, frozen: false}
    "Q.yaw": {at_start: 7.415920820364953e-07, at_first_optimum: 0.007722657246817211, frozen: false}
    "Q.vx": {at_start: 0.09920127383212184, at_first_optimum: -0.007856462710888303, frozen: false}
    "Q.vy": {at_start: 0.1769083802248217, at_first_optimum: 0.021868802557940034, frozen: false}
    "Q.vz": {at_start: 6.988684155489684e-05, at_first_optimum: -0.004251326838923365, frozen: false}
    "Q.vroll": {at_start: -2.782647596330351e-10, at_first_optimum: 1.66309492389681e-09, frozen: true}
    "Q.vpitch": {at_start: -1.874980809008976e-10, at_first_optimum: -3.435523711405126e-09, frozen: true}
    "Q.vyaw": {at_start: -2.742710841002977e-10, at_first_optimum: -2.95073404469441e-09, frozen: true}
    "Q.ax": {at_start: -3.7144081830313e-08, at_first_optimum: 6.911717592725461e-05, frozen: false}
    "Q.ay": {at_start: 1.8027270952771168e-07, at_first_optimum: 0.00020816654210679793, frozen: false}
    "Q.az": {at_start: 4.014521027736246e-11, at_first_optimum: 1.0200751481149935e-07, frozen: true}
    "R.imu0.orientation": {at_start: 4.3542794386102205e-06, at_first_optimum: -0.003671095519949308, frozen: false}
    "R.imu0.angular_velocity": {at_start: 7.394295612205081e-10, at_first_optimum: 1.6588046432132665e-07, frozen: true}
    "R.imu0.linear_acceleration": {at_start: -1.252749016670885e-07, at_first_optimum: -0.0002773814712187297, frozen: false}
    "R.pose0": {at_start: 0.0015244058852445248, at_first_optimum: -0.007428274431715177, frozen: false}
    "R.twist0": {at_start: 0.0013840789000132392, at_first_optimum: 8.418623160294664e-06, frozen: false}
    "R.pose1": {at_start: -0.34571715546253795, at_first_optimum: -0.008966708288315748, frozen: false}
objective:
  training_before: 0.8712113282591523
  training_after: 0.3100329816313845
validation_mse:
  configured: {x: 0.43629561087317087, y: 0.8261863713228788, z: 0.00019055679047506123, roll: 2.469865099190938e-05, pitch: 2.4827389434186103e-05, yaw: 0.00040090901867802676}
  tuned: {x: 0.1798759427043704, y: 0.36367960838205843, z: 0.00020742611978287177, roll: 2.1950683326641326e-06, pitch: 0.00027074494787133015, yaw: 0.003040451801847824}
  tuned_ci95: {x: 0.0842075120753833, y: 0.16627359896961483, z: 7.4580060048688286e-06, roll: 6.472632270941166e-07, pitch: 0.00016087237544624143, yaw: 0.0018383522945626483}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.07804910108828907, 0.5281195441136802, 0.03638000950118305, 0.2277554924493159, 0.18702169448314887, 0.20397193388834858, 0.4583346047450403, 0.021339453971053246, 0.6758160762456755, 0.20040179268956518, 0.1831289493152256, 0.17412981785762355, 0.10603933207172378, 0.12244478240437066, 0.012194509187547765, 0.1919214830296386, 0.02118779443110956, 0.016225049828876584, 0.06070936893030917, 0.09234806385568256]
  y: [0.037983725307959945, 0.19070182711322814, 0.30261916174179854, 0.1101864696375372, 1.2330731542328577, 1.0010336486412335, 0.30229217255040486, 0.04954640639220422, 0.6478451070755489, 0.09454991640867187, 0.049406150524958455, 0.23452332324352632, 0.12910987425134723, 0.602309370250649, 0.6261914053444991, 0.21452110632778412, 0.023634504568828464, 0.8953782102943382, 0.40552088743486964, 0.12316574629892221]
values:
  "Q.ax": 0.06142697299473644
  "Q.ay": 0.003677874793860473
  "Q.az": 0.13843594334959866
  "Q.pitch": 0.00012004733890337613
  "Q.roll": 0.03794801644990593
  "Q.vpitch": 0.1385854439306188
  "Q.vroll": 0.1382118373418092
  "Q.vx": 99.99834934670707
  "Q.vy": 28.39667572661542
  "Q.vyaw": 0.138526035267833
  "Q.vz": 2.366234158282483
  "Q.x": 5.5537659251507896e-08
  "Q.y": 0.00015559008580631078
  "Q.yaw": 1.806484399006169e-05
  "Q.z": 0.01802800669437854
  "R.imu0.angular_velocity": 1.2735508442799524
  "R.imu0.linear_acceleration": 102.25067931844197
  "R.imu0.orientation": 5979.812192929455
  "R.pose0": 16.5780879213879
  "R.pose1": 6336.525261625403
  "R.twist0": 0.0011908452498175853
