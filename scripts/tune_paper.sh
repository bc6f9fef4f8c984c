#!/usr/bin/env bash
# Re-tunes every committed study under tuning/studies into tuning/tuned/<study>/ and rewrites the
# comparison tuning/tuned/README.md. Deterministic: the same inputs give the same files.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${NAVTUNE_BUILD_DIR:-build}"
# Studies that start from another study's result (start_from) run after the others.
tune() {
  local name
  name=$(basename "$1" .yaml)
  rm -rf "tuning/tuned/$name"
  "$BUILD_DIR/navtune" tune "$1" --out "tuning/tuned/$name" --quiet
}
for study in tuning/studies/*.yaml; do
  grep -q '^start_from:' "$study" || tune "$study"
done
for study in tuning/studies/*.yaml; do
  if grep -q '^start_from:' "$study"; then tune "$study"; fi
done
"$BUILD_DIR/navtune" summarise-tuned tuning/tuned --out tuning/tuned/README.md
