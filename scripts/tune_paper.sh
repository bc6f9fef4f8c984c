#!/usr/bin/env bash
# Re-tunes every committed study under tuning/studies into tuning/tuned/<study>/ and rewrites the
# comparison tuning/tuned/README.md. Deterministic: the same inputs give the same files.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${NAVTUNE_BUILD_DIR:-build}"
# Studies that start from another study's result (start_from) run after the others.
# Studies on recordings (their data under tests/data/) go to tuning/tuned/recordings/.
tune() {
  local out
  out="tuning/tuned/$(basename "$1" .yaml)"
  if grep -q '^recordings:' "$1"; then out="tuning/tuned/recordings/$(basename "$1" .yaml)"; fi
  rm -rf "$out"
  "$BUILD_DIR/navtune" tune "$1" --out "$out" --quiet
  # A recording study's ROS 1 parameter file beside the ROS 2 one (test1's launch is noetic).
  if grep -q '^recordings:' "$1"; then "$BUILD_DIR/navtune" export-rl "$out/tuned.yaml" --ros1 --out "$out/ekf-ros1.yaml"; fi
}
for study in tuning/studies/*.yaml; do
  grep -q '^start_from:' "$study" || tune "$study"
done
for study in tuning/studies/*.yaml; do
  if grep -q '^start_from:' "$study"; then tune "$study"; fi
done
"$BUILD_DIR/navtune" summarise-tuned tuning/tuned --out tuning/tuned/README.md
