# A filter tuned on recordings by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned-recording/1
name: "sonia-auv7-likelihood"
navtune_version: 0.1.0
input_hash: "99973f43ac1b77da"
study: "tuning/studies/sonia-auv7-likelihood.yaml"
filter: "filter.yaml"
recordings:
  mapping: "../../configs/recordings/sonia-auv7.yaml"
  train: ["../../tests/data/recordings/y10_2017-11-18-22-52-01.bag"]
  validate: ["../../tests/data/recordings/x15_2017-11-18-22-17-01.bag"]
  topics:
    "depth": "/provider_dvl/dvl_pressure"
    "dvl": "/provider_dvl/dvl_twist"
    "imu": "/provider_imu/imu"
optimizer:
  name: ipopt
  status: "Ipopt: optimal solution found"
  success: true
  converged: true
  criterion: "navtune's first-order test (largest elasticity of a parameter free to move 2.47e-08 <= 0.001)"
  largest_elasticity:  # |d log J / d log theta| of a parameter free to move, at the tuned point
    {parameter: "Q.vroll", value: 2.4698151160385132e-08}
  iterations: 214
  evaluations: 2158
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: -8.089572097938179, converged: true, criterion: "navtune's first-order test (largest elasticity of a parameter free to move 2.47e-08 <= 0.001)", iterations: 214, evaluations: 2158, status: "Ipopt: optimal solution found"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # flat: both below the threshold (the training data barely constrain it)
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.z": {at_start: -0.001345722311937822, at_first_optimum: -8.198532460041794e-09, flat: false}
    "Q.roll": {at_start: 5.280500490081416e-06, at_first_optimum: 3.2602268427800987e-10, flat: false}
    "Q.pitch": {at_start: 7.634682359285259e-07, at_first_optimum: 4.793277520934532e-11, flat: true}
    "Q.yaw": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.vx": {at_start: 0.0020696079737136477, at_first_optimum: -3.718374749720834e-09, flat: false}
    "Q.vy": {at_start: 0.002101429012076592, at_first_optimum: -1.0407757130791965e-08, flat: false}
    "Q.vz": {at_start: 0.0022279580033221953, at_first_optimum: -4.0125445538393634e-09, flat: false}
    "Q.vroll": {at_start: 0.004416895249692201, at_first_optimum: 2.4698151160385132e-08, flat: false}
    "Q.vpitch": {at_start: 0.0028257383472196826, at_first_optimum: -1.3545366116706222e-08, flat: false}
    "Q.vyaw": {at_start: 0.007187833814446746, at_first_optimum: 1.2027545907448162e-08, flat: false}
    "Q.ax": {at_start: 0.0002601528741949463, at_first_optimum: -3.855457438886211e-09, flat: false}
    "Q.ay": {at_start: 0.0005148715188181571, at_first_optimum: -2.3767896067263415e-09, flat: false}
    "Q.az": {at_start: -0.0028171434358946782, at_first_optimum: -4.440405966459952e-09, flat: false}
objective:
  kind: innovation_nll
  training_before: -7.879866671778298
  training_after: -8.089572097938179
held_out:
  - recording: "../../tests/data/recordings/x15_2017-11-18-22-17-01.bag"
    window: [0, 8.080141544342041]
    configured:
      nll: -8.394190098214771
      corrections: 1745
      nis:
        "imu0.angular_velocity": {mean: 2.1583528078118612, dof: 3, updates: 808, rejected: 0}
        "imu0.linear_acceleration": {mean: 0.6147129267118336, dof: 3, updates: 809, rejected: 0}
        "twist0": {mean: 0.06566740269560842, dof: 3, updates: 64, rejected: 0}
        "pose0": {mean: 1.1782871743236087, dof: 1, updates: 64, rejected: 0}
    tuned:
      nll: -8.515584647226259
      corrections: 1745
      nis:
        "imu0.angular_velocity": {mean: 2.952503754762985, dof: 3, updates: 808, rejected: 0}
        "imu0.linear_acceleration": {mean: 0.8066951596005242, dof: 3, updates: 809, rejected: 0}
        "twist0": {mean: 2.3363115974785806, dof: 3, updates: 64, rejected: 0}
        "pose0": {mean: 0.7147589191025887, dof: 1, updates: 64, rejected: 0}
consistency:  # the tuned filter on the held-out data, pooled; innovation tests only (no truth) (docs/consistency.md)
  verdict: fail
  runs: 1
  lags: 5
  innovations: true
  inputs:
    "imu0.angular_velocity":
      verdict: fail
      nis: {mean: 2.952503754762985, dof_sum: 2424, updates: 808, rejected: 0, band: [2.833461039856653, 3.171227557845737], verdict: pass}
      components:
        "vroll": {samples: 798, skipped: 10, mean_sigma: -0.024584039974577965, mean_limit: 0.0693819729562074, mean: pass, rho: [-0.0423686244966464, 0.1040516360801544, 0.13994926714143993, 0.1398628950037889, 0.08979963995582407], rho_limit: [0.06925175956720188, 0.06920830066140489, 0.06916481444871586, 0.06912130087759616, 0.06907775989634475], ljung_box: 48.068801018074254, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vpitch": {samples: 798, skipped: 10, mean_sigma: 0.024706726452055457, mean_limit: 0.0693819729562074, mean: pass, rho: [-0.03506581905282297, 0.08703634091657465, 0.12317111530776274, 0.17702879973333474, 0.15725758908493193], rho_limit: [0.06925175956720188, 0.06920830066140489, 0.06916481444871586, 0.06912130087759616, 0.06907775989634475], ljung_box: 64.34947010803029, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vyaw": {samples: 798, skipped: 10, mean_sigma: 0.011937499589132443, mean_limit: 0.0693819729562074, mean: pass, rho: [0.056126923946554316, 0.0727253118545379, 0.122601290263056, 0.04428884733892449, 0.09208714081002578], rho_limit: [0.06925175956720188, 0.06920830066140489, 0.06916481444871586, 0.06912130087759616, 0.06907775989634475], ljung_box: 27.239307764304943, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.linear_acceleration":
      verdict: fail
      nis: {mean: 0.8066951596005242, dof_sum: 2427, updates: 809, rejected: 0, band: [2.8335625372180533, 3.171120265280691], verdict: low}
      components:
        "ax": {samples: 799, skipped: 10, mean_sigma: 0.006820563569716115, mean_limit: 0.06933854135698665, mean: pass, rho: [0.7050646435403969, 0.7235397576207574, 0.6671820307843451, 0.6123784564902393, 0.5484725192819146], rho_limit: [0.06920857209303495, 0.06916519473240067, 0.06912179015032087, 0.0690783582954827, 0.06903489911641193], ljung_box: 1721.3351702214397, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "ay": {samples: 799, skipped: 10, mean_sigma: -0.01977935310678688, mean_limit: 0.06933854135698665, mean: pass, rho: [0.9219057873200615, 0.8971898794524796, 0.8613392395921543, 0.8196834152357187, 0.7772269504569617], rho_limit: [0.06920857209303495, 0.06916519473240067, 0.06912179015032087, 0.0690783582954827, 0.06903489911641193], ljung_box: 2952.3206566054437, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "az": {samples: 799, skipped: 10, mean_sigma: -0.0019420707176995814, mean_limit: 0.06933854135698665, mean: pass, rho: [0.4563604449376355, 0.3050663071187974, 0.25938282815069913, 0.33177761670232764, 0.3723747736778601], rho_limit: [0.06920857209303495, 0.06916519473240067, 0.06912179015032087, 0.0690783582954827, 0.06903489911641193], ljung_box: 496.23891838420053, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "twist0":
      verdict: fail
      nis: {mean: 2.3363115974785806, dof_sum: 192, updates: 64, rejected: 0, band: [2.4300096317185815, 3.6291429257361165], verdict: low}
      components:
        "vx": {samples: 54, skipped: 10, mean_sigma: -0.12323899442537592, mean_limit: 0.26671731535307275, mean: pass, rho: [0.6229749565059889, 0.05569637608599655, -0.3409444418508198, -0.4254551498440061, -0.22758818662203617], rho_limit: [0.25947476805438047, 0.2570152360712932, 0.2545319388381163, 0.25202417384965003, 0.24949120329283486], ljung_box: 43.36066086310744, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vy": {samples: 54, skipped: 10, mean_sigma: 0.38086255447744216, mean_limit: 0.26671731535307275, mean: high, rho: [0.7818217095300365, 0.3566735224242423, -0.07264045398097964, -0.3062273914370126, -0.2535906795051416], rho_limit: [0.25947476805438047, 0.2570152360712932, 0.2545319388381163, 0.25202417384965003, 0.24949120329283486], ljung_box: 52.22680925967854, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vz": {samples: 54, skipped: 10, mean_sigma: 0.3114597030443772, mean_limit: 0.26671731535307275, mean: high, rho: [0.6502416361804016, 0.043705692608087786, -0.4710070337936664, -0.615678726284914, -0.3965000969944255], rho_limit: [0.25947476805438047, 0.2570152360712932, 0.2545319388381163, 0.25202417384965003, 0.24949120329283486], ljung_box: 70.01749847244558, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "pose0":
      verdict: fail
      nis: {mean: 0.7147589191025887, dof_sum: 64, updates: 64, rejected: 0, band: [0.6839992597276429, 1.375063296976524], verdict: pass}
      components:
        "z": {samples: 54, skipped: 10, mean_sigma: 0.0027700999712061466, mean_limit: 0.26671731535307275, mean: pass, rho: [-0.4906216545872075, -0.01301311573949712, 0.12819106893611495, -0.15424079677741412, 0.1000278475681086], rho_limit: [0.25947476805438047, 0.2570152360712932, 0.2545319388381163, 0.25202417384965003, 0.24949120329283486], ljung_box: 16.774617180287326, ljung_box_limit: 11.070497693516351, whiteness: fail}
values:
  "Q.x": 0.03560503973172267
  "Q.y": 0.03560503973172267
  "Q.z": 0.0996135019897311
  "Q.roll": 1.9017581378647648e-06
  "Q.pitch": 3.272931231042253e-06
  "Q.yaw": 0.04158972694145786
  "Q.vx": 0.0005076328550635037
  "Q.vy": 0.00033044687405310016
  "Q.vz": 9.541367802921592e-05
  "Q.vroll": 0.004139351306190706
  "Q.vpitch": 0.0061369550264603724
  "Q.vyaw": 0.004309040205330352
  "Q.ax": 0.006169845327910736
  "Q.ay": 0.002165253172948317
  "Q.az": 0.060747205531162835
