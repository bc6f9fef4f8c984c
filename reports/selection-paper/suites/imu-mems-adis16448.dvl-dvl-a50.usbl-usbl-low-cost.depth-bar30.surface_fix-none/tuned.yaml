# A tuned filter written by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned/1
name: "paper: imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
navtune_version: 0.1.0
input_hash: "cce681408c480309"
study: "configs/selection/paper.yaml"
scenario: "paper+imu-mems-adis16448.dvl-dvl-a50.usbl-usbl-low-cost.depth-bar30.surface_fix-none"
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
  evaluations: 216
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 1.098462087483057, converged: false, iterations: 60, evaluations: 216, status: "Ipopt: stopped at the iteration limit before converging"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # frozen (both below the threshold): held at its start value in the other starts
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0.001683022279790899, at_first_optimum: 3.554897842479333e-07, frozen: false}
    "Q.y": {at_start: 0.013769565162294752, at_first_optimum: 4.988611747464142e-08, frozen: false}
    "Q.z": {at_start: -9.697426569537612e-05, at_first_optimum: -4.2829868069523995e-07, frozen: false}
    "Q.roll": {at_start: -1.0897599911690434e-05, at_first_optimum: -0.0006636965728114365, frozen: false}
    "Q.pitch": {at_start: 6.6384239807752435e-06, at_first_optimum: -0.0015868882044942567, frozen: false}
    "Q.yaw": {at_start: 7.73633371916872e-06, at_first_optimum: 0.024820368732788308, frozen: false}
    "Q.vx": {at_start: 0.04572515914946499, at_first_optimum: 0.01223210914011085, frozen: false}
    "Q.vy": {at_start: 0.0007246620843163956, at_first_optimum: 0.006408791820672932, frozen: false}
    "Q.vz": {at_start: -0.00047857717998583466, at_first_optimum: 0.0015152362490869567, frozen: false}
    "Q.vroll": {at_start: -4.663820376441599e-09, at_first_optimum: -1.16847324939455e-08, frozen: true}
    "Q.vpitch": {at_start: -1.2155751805325071e-09, at_first_optimum: -3.43527117037973e-09, frozen: true}
    "Q.vyaw": {at_start: -8.278833412331702e-09, at_first_optimum: -1.3799590460965456e-08, frozen: true}
    "Q.ax": {at_start: -1.1222167022826831e-06, at_first_optimum: -3.3211472186901597e-06, frozen: false}
    "Q.ay": {at_start: 1.142341626177425e-06, at_first_optimum: -1.5419326670049448e-06, frozen: false}
    "Q.az": {at_start: 3.951021316969418e-09, at_first_optimum: 8.527190764209781e-09, frozen: true}
    "R.imu0.orientation": {at_start: -3.0065455371062186e-06, at_first_optimum: -0.021392625299281525, frozen: false}
    "R.imu0.angular_velocity": {at_start: 1.4158676513623813e-08, at_first_optimum: 4.517576749750147e-06, frozen: false}
    "R.imu0.linear_acceleration": {at_start: 1.7044336688201946e-08, at_first_optimum: 4.855360777194252e-06, frozen: false}
    "R.pose0": {at_start: 0.0008322845505601849, at_first_optimum: -2.751031843066496e-06, frozen: false}
    "R.twist0": {at_start: 0.00031331694345024377, at_first_optimum: 1.767979039986581e-06, frozen: false}
    "R.pose1": {at_start: -0.0624729686013389, at_first_optimum: -0.02133677659063688, frozen: false}
objective:
  training_before: 1.410504232461495
  training_after: 1.098462087483057
validation_mse:
  configured: {x: 0.7396237791347773, y: 1.593819392354645, z: 0.00019270798571326613, roll: 9.64586129190474e-05, pitch: 9.694981511652707e-05, yaw: 0.006618127548274194}
  tuned: {x: 0.7941490316548245, y: 1.8193168325295481, z: 0.0014687638277914585, roll: 1.846063203547478e-05, pitch: 2.1590470634419804e-05, yaw: 0.020802848644020277}
  tuned_ci95: {x: 0.2853479367401091, y: 0.708535710296898, z: 1.8219672154718748e-05, roll: 3.435824148136383e-07, pitch: 5.348580312765001e-07, yaw: 0.012463873699671786}
validation_per_seed:  # the tuned filter's MSE on each validation seed, in seed order
  x: [0.13164702346437618, 1.8446652176681813, 0.3975779122451888, 0.6126728940474236, 1.03727493309999, 1.174397057612386, 1.8383278591885588, 0.11643127395095103, 1.7152739839356583, 0.8811623595896937, 0.47852821033218523, 0.6958774264147075, 0.3286264975021459, 0.7182115557159131, 0.2302413770039775, 1.9946143279700286, 0.3572788567529806, 0.26607784534616546, 0.6391346374398584, 0.4249593838161241]
  y: [0.33776423572375813, 1.898908730758169, 2.2318189398053367, 0.8217477678272993, 4.840909536316538, 2.9047276354521654, 0.9691426642787168, 0.1936604843055381, 3.5362132849086207, 0.6751995133102827, 0.23570552102838352, 1.1564491477305943, 0.3826280456337038, 2.632000560315451, 3.4270619751817253, 4.118582303276527, 0.3401679471723592, 3.9295056714120613, 1.2581861815705842, 0.495956504583151]
values:
  "Q.ax": 0.27223383530996037
  "Q.ay": 0.20896623548460594
  "Q.az": 0.23856173853102636
  "Q.pitch": 0.49217843391663996
  "Q.roll": 0.6648309549384793
  "Q.vpitch": 0.2380982913538778
  "Q.vroll": 0.23825448637940333
  "Q.vx": 8.236696936493166
  "Q.vy": 21.545213187576532
  "Q.vyaw": 0.23836074505487356
  "Q.vz": 40.93195461343925
  "Q.x": 3.049549808504282e-06
  "Q.y": 1.935642536737733e-07
  "Q.yaw": 1.3659070768604873e-05
  "Q.z": 8.887001972675771e-06
  "R.imu0.angular_velocity": 1.0718899555274444
  "R.imu0.linear_acceleration": 1.0679276468065513
  "R.imu0.orientation": 971.1354747196319
  "R.pose0": 0.0021155152104009854
  "R.pose1": 44.6348850926261
  "R.twist0": 0.22246846838683945
