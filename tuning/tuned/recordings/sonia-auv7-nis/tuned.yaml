# A filter tuned on recordings by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned-recording/1
name: "sonia-auv7-nis"
navtune_version: 0.1.0
input_hash: "d5ca2ad1a813ead1"
study: "tuning/studies/sonia-auv7-nis.yaml"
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
  criterion: "Ipopt's optimality (scaled KKT error below 1e-06)"
  largest_elasticity:  # |d log J / d log theta| of a parameter free to move, at the tuned point
    {parameter: "Q.roll", value: 6.457931268553837e-09}
  at_bounds:  # held there by a gradient pointing out of the box: the bound or the model limits the fit
    "Q.ax": {bound: lower, elasticity: 6.553378945737816e-06}
    "Q.ay": {bound: lower, elasticity: 6.385130246978909e-06}
  iterations: 241
  evaluations: 874
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: -8.075157773585733, converged: true, criterion: "Ipopt's optimality (scaled KKT error below 1e-06)", iterations: 241, evaluations: 874, status: "Ipopt: optimal solution found"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # flat: both below the threshold (the training data barely constrain it)
  elasticity_below: 1e-06
  parameters:
    "Q.x": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.y": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.z": {at_start: -0.001345722311937822, at_first_optimum: 1.518256214382615e-08, flat: false}
    "Q.roll": {at_start: 5.280500490081416e-06, at_first_optimum: 6.458781550299121e-09, flat: false}
    "Q.pitch": {at_start: 7.634682359285259e-07, at_first_optimum: 5.739105991852867e-10, flat: true}
    "Q.yaw": {at_start: 0, at_first_optimum: 0, flat: true}
    "Q.vx": {at_start: 0.0020696079737136477, at_first_optimum: -0.00031994285588862964, flat: false}
    "Q.vy": {at_start: 0.002101429012076592, at_first_optimum: -0.0002992119798306528, flat: false}
    "Q.vz": {at_start: 0.0022279580033221953, at_first_optimum: -6.505509707661367e-05, flat: false}
    "Q.vroll": {at_start: 0.004416895249692201, at_first_optimum: -4.780758034318148e-09, flat: false}
    "Q.vpitch": {at_start: 0.0028257383472196826, at_first_optimum: 5.857937815527341e-10, flat: false}
    "Q.vyaw": {at_start: 0.007187833814446746, at_first_optimum: -4.5079447856986365e-09, flat: false}
    "Q.ax": {at_start: 0.0002601528741949463, at_first_optimum: 3.1748111614863416e-06, flat: false}
    "Q.ay": {at_start: 0.0005148715188181571, at_first_optimum: 3.726939551120722e-06, flat: false}
    "Q.az": {at_start: -0.0028171434358946782, at_first_optimum: -0.0018512311168243547, flat: false}
objective:
  kind: innovation_nll
  training_before: -7.879866671778298
  training_after: -8.075157773585733
subject_to:  # each input's NIS per dof over the training recordings at the tuned point, held in its band
  "nis_imu0.angular_velocity": {band: [0.9689418706373969, 1.031541238554501], training: 0.9818729744406991, satisfied: true}
  "nis_imu0.linear_acceleration": {band: [0.9689418706373969, 1.031541238554501], training: 0.9689418609718007, satisfied: true}
  "nis_twist0": {band: [0.8923561527153755, 1.1136849029050158], training: 0.8923561430595979, satisfied: true}
  "nis_pose0": {band: [0.8174881277639947, 1.2006266862682424], training: 1.029952298648351, satisfied: true}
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
      nll: -8.438754980193496
      corrections: 1745
      nis:
        "imu0.angular_velocity": {mean: 2.952505888298742, dof: 3, updates: 808, rejected: 0}
        "imu0.linear_acceleration": {mean: 1.216749315254925, dof: 3, updates: 809, rejected: 0}
        "twist0": {mean: 4.453838661829968, dof: 3, updates: 64, rejected: 0}
        "pose0": {mean: 0.7147830603568148, dof: 1, updates: 64, rejected: 0}
consistency:  # the tuned filter on the held-out data, pooled; innovation tests only (no truth) (docs/consistency.md)
  verdict: fail
  runs: 1
  lags: 5
  innovations: true
  inputs:
    "imu0.angular_velocity":
      verdict: fail
      nis: {mean: 2.952505888298742, dof_sum: 2424, updates: 808, rejected: 0, band: [2.833461039856653, 3.171227557845737], verdict: pass}
      components:
        "vroll": {samples: 798, skipped: 10, mean_sigma: -0.024584105276400488, mean_limit: 0.0693819729562074, mean: pass, rho: [-0.0423674345910422, 0.10405239814389652, 0.13994988846837497, 0.13986345048969764, 0.08980021204171984], rho_limit: [0.06925175956720188, 0.06920830066140489, 0.06916481444871586, 0.06912130087759616, 0.06907775989634475], ljung_box: 48.069194745224095, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vpitch": {samples: 798, skipped: 10, mean_sigma: 0.024706695627861874, mean_limit: 0.0693819729562074, mean: pass, rho: [-0.03506632644601416, 0.0870360287629772, 0.12317085423247558, 0.17702857436438396, 0.1572573648308168], rho_limit: [0.06925175956720188, 0.06920830066140489, 0.06916481444871586, 0.06912130087759616, 0.06907775989634475], ljung_box: 64.34928244993353, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vyaw": {samples: 798, skipped: 10, mean_sigma: 0.011937521355309394, mean_limit: 0.0693819729562074, mean: pass, rho: [0.05612778445914503, 0.07272589871123163, 0.12260166501475823, 0.044289187371572454, 0.09208733222745179], rho_limit: [0.06925175956720188, 0.06920830066140489, 0.06916481444871586, 0.06912130087759616, 0.06907775989634475], ljung_box: 27.239579985027508, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.linear_acceleration":
      verdict: fail
      nis: {mean: 1.216749315254925, dof_sum: 2427, updates: 809, rejected: 0, band: [2.8335625372180533, 3.171120265280691], verdict: low}
      components:
        "ax": {samples: 799, skipped: 10, mean_sigma: 0.07032164696091407, mean_limit: 0.06933854135698665, mean: high, rho: [0.8204133021936791, 0.8270477974876826, 0.7862058157297533, 0.744242204648726, 0.6941057064939778], rho_limit: [0.06920857209303495, 0.06916519473240067, 0.06912179015032087, 0.0690783582954827, 0.06903489911641193], ljung_box: 2420.2976971513494, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "ay": {samples: 799, skipped: 10, mean_sigma: -0.020605577481968992, mean_limit: 0.06933854135698665, mean: pass, rho: [0.9432137063525796, 0.9236802903919367, 0.8946977500803942, 0.8608163348720151, 0.8250783611479856], rho_limit: [0.06920857209303495, 0.06916519473240067, 0.06912179015032087, 0.0690783582954827, 0.06903489911641193], ljung_box: 3187.474119448536, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "az": {samples: 799, skipped: 10, mean_sigma: -0.005603759168596289, mean_limit: 0.06933854135698665, mean: pass, rho: [0.6371828831677542, 0.5268615568964057, 0.48535135333906543, 0.5219202729547204, 0.5368898572108186], rho_limit: [0.06920857209303495, 0.06916519473240067, 0.06912179015032087, 0.0690783582954827, 0.06903489911641193], ljung_box: 1189.5502490304773, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "twist0":
      verdict: fail
      nis: {mean: 4.453838661829968, dof_sum: 192, updates: 64, rejected: 0, band: [2.4300096317185815, 3.6291429257361165], verdict: high}
      components:
        "vx": {samples: 54, skipped: 10, mean_sigma: -0.011328281117183705, mean_limit: 0.26671731535307275, mean: pass, rho: [0.6968886141107662, 0.17432840891005147, -0.2557206997804438, -0.36506026131844005, -0.18035601717486283], rho_limit: [0.25947476805438047, 0.2570152360712932, 0.2545319388381163, 0.25202417384965003, 0.24949120329283486], ljung_box: 43.422065251608224, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vy": {samples: 54, skipped: 10, mean_sigma: 0.45718235084109193, mean_limit: 0.26671731535307275, mean: high, rho: [0.7821645565236366, 0.3174056295503254, -0.16068515662582555, -0.4272325106277249, -0.3748349392844643], rho_limit: [0.25947476805438047, 0.2570152360712932, 0.2545319388381163, 0.25202417384965003, 0.24949120329283486], ljung_box: 62.006116343766095, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vz": {samples: 54, skipped: 10, mean_sigma: 0.36926474408747434, mean_limit: 0.26671731535307275, mean: high, rho: [0.6568240330234753, 0.06513871227157757, -0.4382258787961665, -0.5837110894515256, -0.37659961857177626], rho_limit: [0.25947476805438047, 0.2570152360712932, 0.2545319388381163, 0.25202417384965003, 0.24949120329283486], ljung_box: 65.60837303016736, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "pose0":
      verdict: fail
      nis: {mean: 0.7147830603568148, dof_sum: 64, updates: 64, rejected: 0, band: [0.6839992597276429, 1.375063296976524], verdict: pass}
      components:
        "z": {samples: 54, skipped: 10, mean_sigma: 0.003350291090911219, mean_limit: 0.26671731535307275, mean: pass, rho: [-0.493249942049089, -0.013489444013228517, 0.12899569935821792, -0.15294768826831998, 0.10172912911301135], rho_limit: [0.25947476805438047, 0.2570152360712932, 0.2545319388381163, 0.25202417384965003, 0.24949120329283486], ljung_box: 16.93232296825804, ljung_box_limit: 11.070497693516351, whiteness: fail}
values:
  "Q.x": 0.037012120296170875
  "Q.y": 0.037012120296170875
  "Q.z": 0.09961241617590746
  "Q.roll": 3.761228480906131e-05
  "Q.pitch": 3.80931706690232e-05
  "Q.yaw": 0.043341108544822274
  "Q.vx": 0.00033560342096981274
  "Q.vy": 0.0002883789282623553
  "Q.vz": 4.0732939989163095e-05
  "Q.vroll": 0.004139327828426801
  "Q.vpitch": 0.006136969707097137
  "Q.vyaw": 0.004309020901790829
  "Q.ax": 1.0000000000000004e-06
  "Q.ay": 1.0000000000000004e-06
  "Q.az": 0.02363041197562987
