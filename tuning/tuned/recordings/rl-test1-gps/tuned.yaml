# A filter tuned on recordings by navtune tune; filter.yaml holds the configuration itself.
format: navtune-tuned-recording/1
name: "rl-test1-gps"
navtune_version: 0.1.0
input_hash: "455da7b370ae1e32"
study: "tuning/studies/rl-test1-gps.yaml"
filter: "filter.yaml"
recordings:
  mapping: "../../configs/recordings/test1.yaml"
  train: ["../../tests/data/recordings/test1.bag"]
  split: {train_until: 0.6}
  reference: {sensor: "gps"}
  topics:
    "gps": "/fix"
    "imu": "/imu/data"
    "odom": "/husky_velocity_controller/odom"
optimizer:
  name: "nlopt:LN_BOBYQA"
  status: "NLopt: stopped (the objective changed by less than its relative tolerance) (after a plateau escape from 17.1 by a far probe at 17)"
  success: true
  converged: true
  criterion: "navtune's first-order test (largest elasticity of a parameter free to move 4.51e-06 <= 0.001, by central differences)"
  largest_elasticity:  # |d log J / d log theta| of a parameter free to move, at the tuned point
    {parameter: "Q.az", value: 4.509894545054159e-06}
  at_bounds:  # held there by a gradient pointing out of the box: the bound or the model limits the fit
    "Q.vx": {bound: lower, elasticity: 0.0003747627085350193}
    "Q.vy": {bound: lower, elasticity: 4.0279111078472604e-05}
    "Q.ax": {bound: lower, elasticity: 0.002146033019794877}
    "Q.ay": {bound: upper, elasticity: -0.0009496727521695621}
  iterations: 143
  evaluations: 255
starts:  # every start in order; the chosen one's optimum is the tuned filter
  chosen: 0
  runs:
    - {origin: configured, value: 16.998135093176924, converged: true, criterion: "navtune's first-order test (largest elasticity of a parameter free to move 4.51e-06 <= 0.001, by central differences)", iterations: 143, evaluations: 255, status: "NLopt: stopped (the objective changed by less than its relative tolerance) (after a plateau escape from 17.1 by a far probe at 17)"}
screening:  # elasticity d log J / d log theta at the configured start and at the first start's optimum;
           # flat: both below the threshold (the training data barely constrain it)
  elasticity_below: 1e-06
  note: "not applied: screening needs the exact gradient, which this optimiser does not use"
objective:
  kind: reference_mse
  training_before: 17.415968732837438
  training_after: 16.998135093176924
held_out:
  - recording: "../../tests/data/recordings/test1.bag, after the first 237.2 s"
    window: [237.2056543827057, 395.34275698661804]
    configured:
      nll: 17.483384154544225
      corrections: 15817
      reference: {samples: 396, horizontal_rms: 50.77068631753972, final_horizontal_error: 72.72038121695685}
      nis:
        "odom0.twist": {mean: 0.39089673482512066, dof: 3, updates: 1582, rejected: 0}
        "imu0.orientation": {mean: 0.0018449680286397932, dof: 3, updates: 4745, rejected: 0}
        "imu0.angular_velocity": {mean: 1.9978056188799933, dof: 2, updates: 4745, rejected: 0}
        "imu0.linear_acceleration": {mean: 163.81016825820336, dof: 3, updates: 4745, rejected: 0}
    tuned:
      nll: 15.87737759043653
      corrections: 15817
      reference: {samples: 396, horizontal_rms: 50.32822247921075, final_horizontal_error: 71.9988945268302}
      nis:
        "odom0.twist": {mean: 15.794289011281748, dof: 3, updates: 1582, rejected: 0}
        "imu0.orientation": {mean: 0.0015037622784181768, dof: 3, updates: 4745, rejected: 0}
        "imu0.angular_velocity": {mean: 0.5105889415604422, dof: 2, updates: 4745, rejected: 0}
        "imu0.linear_acceleration": {mean: 141.20541297567135, dof: 3, updates: 4745, rejected: 0}
consistency:  # the tuned filter on the held-out data, pooled; innovation tests only (no truth) (docs/consistency.md)
  verdict: fail
  runs: 1
  lags: 5
  innovations: true
  inputs:
    "odom0.twist":
      verdict: fail
      nis: {mean: 15.794289011281748, dof_sum: 4746, updates: 1582, rejected: 0, band: [2.880498167749529, 3.121896583800981], verdict: high}
      components:
        "vx": {samples: 1572, skipped: 10, mean_sigma: 0.10408788662298207, mean_limit: 0.04943355231610548, mean: high, rho: [0.9788339587107728, 0.9701794816133026, 0.9380160496415819, 0.9097048774870669, 0.8696514412268457], rho_limit: [0.04938642036292973, 0.049370699713044586, 0.0493549740557853, 0.04933924338636398, 0.049323507699985024], ljung_box: 6880.12784216816, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vy": {samples: 1572, skipped: 10, mean_sigma: 0.3135731155908468, mean_limit: 0.04943355231610548, mean: high, rho: [0.6321036653538022, 0.48142907465627777, 0.38766566509888634, 0.4930962439464798, 0.5702875300829577], rho_limit: [0.04938642036292973, 0.049370699713044586, 0.0493549740557853, 0.04933924338636398, 0.049323507699985024], ljung_box: 2128.8041183940645, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vz": {samples: 1572, skipped: 10, mean_sigma: 0.07008212257351853, mean_limit: 0.04943355231610548, mean: high, rho: [0.7113574603996573, 0.6701032870391533, 0.6498140465802296, 0.605449590608229, 0.591400220155783], rho_limit: [0.04938642036292973, 0.049370699713044586, 0.0493549740557853, 0.04933924338636398, 0.049323507699985024], ljung_box: 3301.311072713299, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.orientation":
      verdict: fail
      nis: {mean: 0.0015037622784181768, dof_sum: 14235, updates: 4745, rejected: 0, band: [2.9307044369752027, 3.0700939979009467], verdict: low}
      components:
        "roll": {samples: 4735, skipped: 10, mean_sigma: -5.4503627017791675e-06, mean_limit: 0.028483155401852277, mean: pass, rho: [0.7654785456039803, 0.42052621712741095, 0.169136062342039, 0.0204656284735825, -0.09107416120448486], rho_limit: [0.0284741346081496, 0.02847112704177119, 0.028468119157652946, 0.028465110955694147, 0.028462102435794], ljung_box: 3791.238137965885, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "pitch": {samples: 4735, skipped: 10, mean_sigma: 0.000993566656382119, mean_limit: 0.028483155401852277, mean: pass, rho: [0.6175346006054501, 0.207322907711797, 0.23075080110480578, 0.41199149626491, 0.4688513346601356], rho_limit: [0.0284741346081496, 0.02847112704177119, 0.028468119157652946, 0.028465110955694147, 0.028462102435794], ljung_box: 4110.032591004377, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "yaw": {samples: 4735, skipped: 10, mean_sigma: -0.00031573571010468543, mean_limit: 0.028483155401852277, mean: pass, rho: [0.5176838557372317, 0.17258387011642484, 0.23483804138978026, 0.289441672853115, 0.287571127635021], rho_limit: [0.0284741346081496, 0.02847112704177119, 0.028468119157652946, 0.028465110955694147, 0.028462102435794], ljung_box: 2461.6612434835934, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.angular_velocity":
      verdict: fail
      nis: {mean: 0.5105889415604422, dof_sum: 9490, updates: 4745, rejected: 0, band: [1.9434940161812748, 2.0573044146615516], verdict: low}
      components:
        "vpitch": {samples: 4735, skipped: 10, mean_sigma: 0.00034436912307803254, mean_limit: 0.028483155401852277, mean: pass, rho: [0.14685786769040046, -0.5158862320968767, -0.20684456366396867, 0.12046510155949212, 0.29606981856713466], rho_limit: [0.0284741346081496, 0.02847112704177119, 0.028468119157652946, 0.028465110955694147, 0.028462102435794], ljung_box: 2050.688802802956, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "vyaw": {samples: 4735, skipped: 10, mean_sigma: -3.370687617407656e-05, mean_limit: 0.028483155401852277, mean: pass, rho: [0.43443651728583266, -0.1058143245476339, 0.03299395770160573, 0.16154093048927454, 0.11987902953827645], rho_limit: [0.0284741346081496, 0.02847112704177119, 0.028468119157652946, 0.028465110955694147, 0.028462102435794], ljung_box: 1144.3140497536408, ljung_box_limit: 11.070497693516351, whiteness: fail}
    "imu0.linear_acceleration":
      verdict: fail
      nis: {mean: 141.20541297567135, dof_sum: 14235, updates: 4745, rejected: 0, band: [2.9307044369752027, 3.0700939979009467], verdict: high}
      components:
        "ax": {samples: 4735, skipped: 10, mean_sigma: -0.14638342218774883, mean_limit: 0.028483155401852277, mean: low, rho: [0.1156118104565052, -0.3292948681074752, 0.08617453434786411, 0.03957998401768039, 0.004483482645087415], rho_limit: [0.0284741346081496, 0.02847112704177119, 0.028468119157652946, 0.028465110955694147, 0.028462102435794], ljung_box: 619.9246815986329, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "ay": {samples: 4735, skipped: 10, mean_sigma: -0.0013031377494166373, mean_limit: 0.028483155401852277, mean: pass, rho: [-0.16505172685453237, -0.2838916879622031, -0.20821631267878138, 0.0036407392930916833, 0.27348162937005066], rho_limit: [0.0284741346081496, 0.02847112704177119, 0.028468119157652946, 0.028465110955694147, 0.028462102435794], ljung_box: 1071.236652206264, ljung_box_limit: 11.070497693516351, whiteness: fail}
        "az": {samples: 4735, skipped: 10, mean_sigma: -0.013203019174629451, mean_limit: 0.028483155401852277, mean: pass, rho: [-0.26722801515411637, -0.37405129952612426, 0.36855747466057004, -0.2196546184029604, -0.08720030031427706], rho_limit: [0.0284741346081496, 0.02847112704177119, 0.028468119157652946, 0.028465110955694147, 0.028462102435794], ljung_box: 1910.0578674480873, ljung_box_limit: 11.070497693516351, whiteness: fail}
values:
  "Q.x": 0.08533728294533865
  "Q.y": 0.022306255090854307
  "Q.z": 0.008906279355888048
  "Q.roll": 3.0001029917312394
  "Q.pitch": 0.00014851882872586177
  "Q.yaw": 0.5793632567462024
  "Q.vx": 1.0000000000000004e-06
  "Q.vy": 1.0000000000000004e-06
  "Q.vz": 0.0022053384100382926
  "Q.vroll": 0.0009478194808498582
  "Q.vpitch": 0.11454395964552357
  "Q.vyaw": 0.050819290085918
  "Q.ax": 1.0000000000000004e-06
  "Q.ay": 10.000000000000002
  "Q.az": 0.00022061075421158377
