# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "default: imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "f82b79a42628d19c"
study: "configs/selection/default.yaml"
scenario: "litter-survey-1h+imu-mems-xsens-mti.dvl-dvl-a50.usbl-none.depth-bar30.surface_fix-none"
filter: "filter.yaml"
period: none
seeds:
  training: [101, 102]
  validation: {first: 1001, count: 10}
optimizer:
  name: ipopt
  status: "Ipopt: stopped at the iteration limit before converging"
  success: false
  converged: false
  iterations: 20
  evaluations: 79
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 27.640120859159612, converged: false, iterations: 20, evaluations: 79, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, frozen: true}
    "Q.z": {at_start: -0.03206181700758676, at_first_optimum: 1.5406651412441093e-05, frozen: false}
    "Q.roll": {at_start: 0.001120092507715502, at_first_optimum: -7.135981397702243e-06, frozen: false}
    "Q.pitch": {at_start: 9.319274003806555e-05, at_first_optimum: -0.00011288148120882213, frozen: false}
    "Q.yaw": {at_start: 1.4762204644602382e-06, at_first_optimum: 3.788839964937766e-05, frozen: false}
    "Q.vx": {at_start: 0.005059040772930062, at_first_optimum: -0.006011651865456267, frozen: false}
    "Q.vy": {at_start: 0.46677707915925276, at_first_optimum: -0.001438210029510553, frozen: false}
    "Q.vz": {at_start: -0.042204725065007664, at_first_optimum: 0.0011633024957184747, frozen: false}
    "Q.vroll": {at_start: -9.118667457499265e-10, at_first_optimum: -2.2426259196654122e-09, frozen: true}
    "Q.vpitch": {at_start: 3.647488190950212e-10, at_first_optimum: 1.5899326258724592e-09, frozen: true}
    "Q.vyaw": {at_start: 2.366672969983782e-09, at_first_optimum: 1.352047541868825e-08, frozen: true}
    "Q.ax": {at_start: 1.4835449312200874e-07, at_first_optimum: 5.249762089138219e-07, frozen: true}
    "Q.ay": {at_start: -1.301706300055477e-06, at_first_optimum: -1.8215611415855145e-06, frozen: false}
    "Q.az": {at_start: 7.574020548428097e-09, at_first_optimum: 1.319298523871064e-09, frozen: true}
    "R.imu0.orientation": {at_start: -0.0012206664413221644, at_first_optimum: 6.0376408148219235e-05, frozen: false}
    "R.imu0.angular_velocity": {at_start: -1.8171419706016185e-09, at_first_optimum: -1.2902136763446908e-08, frozen: true}
    "R.imu0.linear_acceleration": {at_start: 1.1583813630236966e-06, at_first_optimum: -8.741125417421892e-07, frozen: false}
    "R.pose0": {at_start: -0.39759666957340284, at_first_optimum: 0.004840704158451344, frozen: false}
    "R.twist0": {at_start: 3.297996911238268e-05, at_first_optimum: 0.001454359756726111, frozen: false}
objective:
  training_before: 46.86345277655091
  training_after: 27.640120859159612
validation_mse:
  configured: {x: 5.794877481992737, y: 166.09378523749575, z: 0.0001915527526082865, roll: 2.4765494698159262e-05, pitch: 2.4803574660852737e-05, yaw: 0.00044063597790030987}
  tuned: {x: 3.057803010371251, y: 165.10275796708035, z: 9.163921923724332e-05, roll: 1.9935122652193182e-05, pitch: 8.654807141640004e-06, yaw: 0.0004357741682628687}
  tuned_ci95: {x: 1.6510939847530446, y: 139.07732790041428, z: 2.9925681794750904e-06, roll: 8.117236361474038e-08, pitch: 3.9640458191309124e-08, yaw: 0.0002256929055328137}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [1.265583343888502, 2.576173035161903, 2.1158498558942576, 8.694848592586835, 1.8319199958602304, 2.8041171109576055, 4.472174673948612, 0.4573749115620123, 4.039446370903792, 2.3205422129487556]
  y: [14.190646197245732, 5.304476040186361, 55.27804946550647, 255.26629667993183, 179.04593463949743, 608.5473887863471, 4.101830460078626, 0.5067917209911064, 296.88241255669476, 231.90375312432417]
values:
  "Q.ax": 0.1597722122201285
  "Q.ay": 0.16505385368327904
  "Q.az": 0.1607203636618573
  "Q.pitch": 0.01218052879704868
  "Q.roll": 0.15764696678033838
  "Q.vpitch": 0.1607197961047483
  "Q.vroll": 0.1607272160820324
  "Q.vx": 3.649525000092465
  "Q.vy": 0.0002102412245122406
  "Q.vyaw": 0.16069884907132917
  "Q.vz": 0.8980904412845827
  "Q.x": 0.0009999999939511411
  "Q.y": 0.0009999999939511411
  "Q.yaw": 0.14691680214426003
  "Q.z": 0.000724866312305062
  "R.imu0.angular_velocity": 1.2145165700238671
  "R.imu0.linear_acceleration": 1.1992542953146204
  "R.imu0.orientation": 17.917725363069863
  "R.pose0": 17.485132242966078
  "R.twist0": 0.5695037638831725
