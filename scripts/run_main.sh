#!/usr/bin/env bash
# README command (1): set up, build and run the main job on the bundled default configuration:
#   1. simulate the paper's scenario and run the paper's IMU+DVL+USBL filter over the log, scored
#      against truth (the measurement log a real recording would replace);
#   2. the sensor-suite selection on the default catalog for the litter survey flown for 10
#      minutes (configs/selection/quick.yaml: the default selection's models, target and tuning
#      on a shorter survey, so that it takes minutes): every suite simulated, tuned (Q/R and, with
#      a surface fix, the resurfacing period) and validated, the cheapest one meeting the target
#      chosen, and the cost-versus-accuracy report written. The full one-hour selection with its
#      sensitivity table is configs/selection/default.yaml (see the README for its run time).
# An interrupted run continues where it stopped when started again (the selection resumes).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR="${NAVTUNE_BUILD_DIR:-build}"
OUT="${1:-out}"
"$BUILD_DIR/navtune" simulate configs/scenarios/paper.yaml --seed 1 --out "$OUT/paper-seed1" --overwrite
echo
"$BUILD_DIR/navtune" run configs/filters/paper-imu-dvl-usbl.yaml --log "$OUT/paper-seed1" --trace "$OUT/paper-seed1/trace.csv"
"$BUILD_DIR/navtune" evaluate --log "$OUT/paper-seed1" --json "$OUT/paper-seed1/metrics.json" >/dev/null
echo
echo "== sensor-suite selection (configs/selection/quick.yaml: the litter survey for 10 minutes) =="
# Resume a previous run; if its outcomes belong to other inputs (the selection, catalog, scenario
# or filter changed since), were recorded before the log said whether each suite's tuning
# converged, or the directory has no output marker (an older navtune's), keep them aside as
# selection.stale/ and start afresh.
run_selection() { "$BUILD_DIR/navtune" select configs/selection/quick.yaml --out "$OUT/selection" "$@" 2>&1 | tee "$OUT/select.log"; }
if ! run_selection --resume; then
  grep -qE "belong to other inputs|whether each suite's tuning converged|navtune did not write" "$OUT/select.log" || exit 1
  rm -rf "$OUT/selection.stale"
  mv "$OUT/selection" "$OUT/selection.stale"
  echo "$OUT/selection was written for other inputs or by an older navtune: kept it as $OUT/selection.stale, starting afresh"
  run_selection
fi
rm -f "$OUT/select.log"
echo
echo "main job done:"
echo "  $OUT/paper-seed1/: the simulated log, estimate.csv, trace.csv, metrics.json"
echo "  $OUT/selection/README.md: the selection report (suites.csv, pareto.png, suites/<id>/ tuned files)"
