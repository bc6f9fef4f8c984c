#!/usr/bin/env bash
# README command (1): set up, build and run the main job on the bundled default configuration:
# simulate the paper's scenario, run the paper's IMU+DVL+USBL filter over the log, score it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR="${NAVTUNE_BUILD_DIR:-build}"
OUT="${1:-out/paper-seed1}"
"$BUILD_DIR/navtune" simulate configs/scenarios/paper.yaml --seed 1 --out "$OUT" --overwrite
echo
"$BUILD_DIR/navtune" run configs/filters/paper-imu-dvl-usbl.yaml --log "$OUT" --trace "$OUT/trace.csv"
"$BUILD_DIR/navtune" evaluate --log "$OUT" --json "$OUT/metrics.json" >/dev/null
echo
echo "main job done: log, estimate.csv, trace.csv and metrics.json in $OUT"
