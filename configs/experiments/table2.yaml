# The paper's Table II (underwater-only estimation) for both presets of Table I, over 20 seeds.
# Run: navtune experiment configs/experiments/table2.yaml --out out/table2
name: table2
seeds: {first: 1, count: 20}
runs:
  - {label: IMU, group: as-intended, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu.yaml, preset: as-intended}
  - {label: IMU+USBL, group: as-intended, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu-usbl.yaml, preset: as-intended}
  - {label: IMU+DVL, group: as-intended, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu-dvl.yaml, preset: as-intended}
  - {label: IMU+DVL+USBL, group: as-intended, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu-dvl-usbl.yaml, preset: as-intended}
  - {label: IMU, group: as-run, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu.yaml, preset: as-run}
  - {label: IMU+USBL, group: as-run, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu-usbl.yaml, preset: as-run}
  - {label: IMU+DVL, group: as-run, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu-dvl.yaml, preset: as-run}
  - {label: IMU+DVL+USBL, group: as-run, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu-dvl-usbl.yaml, preset: as-run}
