# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-adis16448.dvl-none.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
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
  evaluations: 301
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 6.035454483996659, converged: false, iterations: 60, evaluations: 301, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: -3.784689652605994e-06, at_first_optimum: 0.0003389772149579591, frozen: false}
    "Q.y": {at_start: -1.1471596226066e-06, at_first_optimum: 1.0951949525325536e-05, frozen: false}
    "Q.z": {at_start: 6.27445554331995e-05, at_first_optimum: 2.2934103217236422e-05, frozen: false}
    "Q.roll": {at_start: -1.9216169034875896e-05, at_first_optimum: -0.0005681832186722572, frozen: false}
    "Q.pitch": {at_start: -3.110904871055988e-05, at_first_optimum: -8.933343756850707e-05, frozen: false}
    "Q.yaw": {at_start: -5.507623179079347e-07, at_first_optimum: 0.00010764913347999478, frozen: false}
    "Q.vx": {at_start: -0.011806914391567792, at_first_optimum: -0.006723406736557724, frozen: false}
    "Q.vy": {at_start: -0.012896413318374182, at_first_optimum: 9.923437481073149e-05, frozen: false}
    "Q.vz": {at_start: 0.000555553122704414, at_first_optimum: 0.0019623129181890304, frozen: false}
    "Q.vroll": {at_start: 4.9466560090303486e-14, at_first_optimum: -9.305652316756415e-09, frozen: true}
    "Q.vpitch": {at_start: -1.1743722710939585e-12, at_first_optimum: -2.5439247694817114e-07, frozen: true}
    "Q.vyaw": {at_start: -1.2963350666071393e-13, at_first_optimum: 0.001315585620801151, frozen: false}
    "Q.ax": {at_start: 2.008679479445445e-08, at_first_optimum: 0.04023674736884168, frozen: false}
    "Q.ay": {at_start: 5.0827486965632e-08, at_first_optimum: 0.09460090472212086, frozen: false}
    "Q.az": {at_start: 4.020439703732969e-10, at_first_optimum: -2.5549257082152162e-06, frozen: false}
    "R.imu0.orientation": {at_start: 5.1300231015810085e-05, at_first_optimum: -0.0006350526680482642, frozen: false}
    "R.imu0.angular_velocity": {at_start: 1.6706749417103772e-12, at_first_optimum: -0.00011980877670788071, frozen: false}
    "R.imu0.linear_acceleration": {at_start: -8.658164178016713e-08, at_first_optimum: -0.13133964172917229, frozen: false}
    "R.pose0": {at_start: -0.0006800985096555407, at_first_optimum: 0.0018037778497455982, frozen: false}
    "R.pose1": {at_start: 0.024769650195692963, at_first_optimum: -0.0012603790787783606, frozen: false}
objective:
  training_before: 15.235074148797237
  training_after: 6.035454483996659
validation_mse:
  configured: {x: 4.485627921862461, y: 9.725270881833186, z: 0.0005305273998844225, roll: 9.645858737124447e-05, pitch: 9.694981526864549e-05, yaw: 0.00661812755557855}
  tuned: {x: 2.5120764055855984, y: 2.514441820297758, z: 0.00020340889281832193, roll: 4.642117218858296e-05, pitch: 9.885805376909868e-05, yaw: 0.007945166376151842}
  tuned_ci95: {x: 0.6202973181843775, y: 0.9698699503619953, z: 7.714405241718377e-06, roll: 4.848738229446021e-07, pitch: 1.1696068020360342e-06, yaw: 0.0021161419155371407}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [1.333348308222904, 3.6956723607743114, 3.468744670711331, 1.4844990218890415, 2.232909535894505, 5.468658393318833, 5.531247298851498, 1.6123810260446414, 1.1718074331170685, 2.7323079237346266, 1.6557679803390506, 1.1425889878553828, 1.413767172381491, 1.9583809515440131, 2.416690458471027, 2.7124396766130925, 2.5249559912318458, 1.5910078071594769, 4.150288223762351, 1.9440648897954695]
  y: [2.7052137010422572, 1.8973925323537695, 2.34122638188662, 1.0852766542850036, 1.0018760839026293, 2.0817603084883896, 3.6953389129406244, 1.2066728297353055, 1.7506241896229002, 1.9869164074682863, 2.6947997586212686, 8.663122458345262, 1.7541509008669687, 1.8687943265162605, 1.5255587366018506, 7.7706513800075125, 1.2641330976074956, 1.209278870572799, 2.6629185900367673, 1.1231302850531844]
values:
  "Q.ax": 1.0000851904212982e-08
  "Q.ay": 1.0000379339845573e-08
  "Q.az": 2.4365375186152514e-07
  "Q.pitch": 0.031443024877564674
  "Q.roll": 0.00022563420598331683
  "Q.vpitch": 9.382136913572454e-08
  "Q.vroll": 9.222536641510218e-08
  "Q.vx": 0.0002095080582380888
  "Q.vy": 1.209446858371524e-08
  "Q.vyaw": 1.0047425377903482e-08
  "Q.vz": 8.843448379864904e-06
  "Q.x": 0.018206272472778465
  "Q.y": 3.297310422969552e-06
  "Q.yaw": 1.0136471977753549e-08
  "Q.z": 1.3274790466640449e-08
  "R.imu0.angular_velocity": 141.59639490515323
  "R.imu0.linear_acceleration": 9999.736393197725
  "R.imu0.orientation": 0.040809621534651584
  "R.pose0": 0.016951186565343564
  "R.pose1": 0.23310514616689246
