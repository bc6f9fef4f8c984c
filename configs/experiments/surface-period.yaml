# IMU+USBL with the paper's surface sensor at several periods (Table III, extended), as-run preset.
# Run: navtune experiment configs/experiments/surface-period.yaml --out out/surface-period
name: surface-period
seeds: {first: 1, count: 20}
runs:
  - {label: no feedback, scenario: ../scenarios/paper.yaml, filter: ../filters/paper-imu-usbl.yaml, preset: as-run}
  - {label: every 1 s, scenario: ../scenarios/paper-surface.yaml, filter: ../filters/paper-imu-usbl-surface.yaml, preset: as-run, resurfacing_period: 1}
  - {label: every 2 s, scenario: ../scenarios/paper-surface.yaml, filter: ../filters/paper-imu-usbl-surface.yaml, preset: as-run, resurfacing_period: 2}
  - {label: every 5 s, scenario: ../scenarios/paper-surface.yaml, filter: ../filters/paper-imu-usbl-surface.yaml, preset: as-run, resurfacing_period: 5}
  - {label: every 10 s, scenario: ../scenarios/paper-surface.yaml, filter: ../filters/paper-imu-usbl-surface.yaml, preset: as-run, resurfacing_period: 10}
  - {label: every 30 s, scenario: ../scenarios/paper-surface.yaml, filter: ../filters/paper-imu-usbl-surface.yaml, preset: as-run, resurfacing_period: 30}
