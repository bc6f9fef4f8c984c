# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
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
  evaluations: 217
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 0.5110267253775682, converged: false, iterations: 60, evaluations: 217, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.03746452210817131, at_first_optimum: 2.5147393022945665e-07, frozen: false}
    "Q.roll": {at_start: -6.560519332306377e-05, at_first_optimum: 0.00242313666503701, frozen: false}
    "Q.pitch": {at_start: 0.000732444446951002, at_first_optimum: -0.00013990413877650344, frozen: false}
    "Q.yaw": {at_start: 1.7084798819243652e-06, at_first_optimum: -0.00017776948281861464, frozen: false}
    "Q.vx": {at_start: 0.2858131644558197, at_first_optimum: -0.0025607387495743482, frozen: false}
    "Q.vy": {at_start: 0.37920977556179325, at_first_optimum: -0.0019291600236542206, frozen: false}
    "Q.vz": {at_start: 0.0032560519730211453, at_first_optimum: -8.907656461074547e-05, frozen: false}
    "Q.vroll": {at_start: 6.319218521826555e-10, at_first_optimum: 8.513828287674963e-09, frozen: true}
    "Q.vpitch": {at_start: 1.3199113391823491e-09, at_first_optimum: -1.206932523130924e-09, frozen: true}
    "Q.vyaw": {at_start: -1.7112027099047964e-09, at_first_optimum: -1.4170500565359e-09, frozen: true}
    "Q.ax": {at_start: -1.5607838115187075e-06, at_first_optimum: -4.3266032622599396e-06, frozen: false}
    "Q.ay": {at_start: -1.6204725523551416e-06, at_first_optimum: 1.149337360998637e-06, frozen: false}
    "Q.az": {at_start: 1.6653400027845374e-09, at_first_optimum: 1.160969209524072e-06, frozen: false}
    "R.imu0.orientation": {at_start: -0.0006725085199875366, at_first_optimum: -0.0026907769599132216, frozen: false}
    "R.imu0.angular_velocity": {at_start: -2.4072203748320213e-10, at_first_optimum: -1.706664868604876e-07, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 3.214251027901776e-06, at_first_optimum: -7.776404709982615e-06, frozen: false}
    "R.pose0": {at_start: -0.6308238657042128, at_first_optimum: 0.0029089835416080704, frozen: false}
    "R.twist0": {at_start: 1.3326328046650775e-05, at_first_optimum: 0.0022655869156952826, frozen: false}
objective:
  training_before: 1.468353205009673
  training_after: 0.5110267253775682
validation_mse:
  configured: {x: 0.1164892687136114, y: 0.3494701608691885, z: 0.0001905543500037158, roll: 2.469865089727751e-05, pitch: 2.4827389471840708e-05, yaw: 0.00040090901870488483}
  tuned: {x: 0.12731396783743992, y: 0.36885697593847666, z: 0.0004563809187333118, roll: 1.807294659375399e-06, pitch: 3.6009007372342624e-06, yaw: 0.0003811586153042092}
  tuned_ci95: {x: 0.05599351304129358, y: 0.13566500642122115, z: 0.00017457139046021477, roll: 4.4440954058349645e-07, pitch: 5.051408358173414e-08, yaw: 0.00011545448846525838}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.1179381457837338, 0.16514514334371772, 0.03862921030974804, 0.22094685558148244, 0.05213747000677868, 0.043471135543114534, 0.14595109084856797, 0.015092796831238875, 0.3423829442296813, 0.219253509448708, 0.42705658450843725, 0.2974164441561768, 0.010175914964125404, 0.04864312234954027, 0.03386623757623866, 0.14116839940933373, 0.01923966871646631, 0.08826367951298349, 0.01771622229348394, 0.10178478133524028]
  y: [0.03050736842734525, 0.17970659201990946, 0.15505813035731128, 0.6000033246782409, 0.45532744620490656, 0.8307570712456275, 0.03745968408274518, 0.042609452739611545, 0.4615930955612794, 0.7008983538691925, 0.22086930541737296, 0.19666018875678914, 0.238338887921048, 0.5811365370847849, 0.8758245880115344, 0.21254674939321572, 0.02760865604125315, 0.7489243460946682, 0.6497144845817767, 0.13159525628091875]
values:
  "Q.ax": 0.19183115318346175
  "Q.ay": 0.17374309465562326
  "Q.az": 0.15320317513681941
  "Q.pitch": 0.14384450526152048
  "Q.roll": 0.011796979697026169
  "Q.vpitch": 0.1539584839603078
  "Q.vroll": 0.15395131300608214
  "Q.vx": 2.164816234594519e-06
  "Q.vy": 18.89054613271617
  "Q.vyaw": 0.15400910011635083
  "Q.vz": 0.006490026808560783
  "Q.x": 0.0009999999935411722
  "Q.y": 0.0009999999935411722
  "Q.yaw": 0.22853568202137248
  "Q.z": 1.154686955575679e-08
  "R.imu0.angular_velocity": 1.2316231214324214
  "R.imu0.linear_acceleration": 0.7867009385931178
  "R.imu0.orientation": 1372.671319956741
  "R.pose0": 461.1966790101916
  "R.twist0": 0.028904500159820296
