#!/usr/bin/env bash
# README command (1): set up, build and run the main job on the bundled default configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR="${NAVTUNE_BUILD_DIR:-build}"
OUT="${1:-out/paper-seed1}"
"$BUILD_DIR/navtune" simulate configs/scenarios/paper.yaml --seed 1 --out "$OUT" --overwrite
