#!/usr/bin/env bash
# Checks the monotonicity shortcut against the exhaustive search on the default catalog: the
# paper-mission selection (configs/selection/paper.yaml) with every suite tuned (no pruning), with and without the shortcut, at a
# reduced tuning budget (10 Ipopt iterations, 2 training and 6 validation seeds, periods 20 and
# 80 s) so that all 81 suites fit in minutes. Prints both answers and every suite the shortcut
# inferred infeasible together with its exhaustive status.
#   bash scripts/check_monotone.sh [OUT]      (default OUT: out/monotone-check)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${NAVTUNE_BUILD_DIR:-build}"
OUT="${1:-out/monotone-check}"
rm -rf "$OUT"
mkdir -p "$OUT"
# The variants live beside the selection so that its relative paths still resolve.
for variant in exhaustive monotone; do
  shortcut=false
  [ "$variant" = monotone ] && shortcut=true
  sed -e "s/^name: paper/name: paper-$variant-check/" \
      -e "s/^search: .*/search: {prune: false, monotone_shortcut: $shortcut}/" \
      -e "s/^optimizer: .*/optimizer: {name: ipopt, max_iterations: 10, max_evaluations: 200}/" \
      -e "s/^training_seeds: .*/training_seeds: {first: 101, count: 2}/" \
      -e "s/^validation_seeds: .*/validation_seeds: {first: 1001, count: 6}/" \
      -e "s/^period_search: .*/period_search: {method: grid, candidates: [20, 80]}/" \
      configs/selection/paper.yaml > "configs/selection/.check-$variant.yaml"
done
trap 'rm -f configs/selection/.check-exhaustive.yaml configs/selection/.check-monotone.yaml' EXIT
"$BUILD_DIR/navtune" select configs/selection/.check-exhaustive.yaml --out "$OUT/exhaustive" -q --threads 1 &
"$BUILD_DIR/navtune" select configs/selection/.check-monotone.yaml --out "$OUT/monotone" -q --threads 1
wait
# suites.csv: id is column 1, status 21, chosen 24.
echo "exhaustive answer: $(awk -F, '$24 == "yes" {print $1}' "$OUT/exhaustive/suites.csv")"
echo "shortcut answer:   $(awk -F, '$24 == "yes" {print $1}' "$OUT/monotone/suites.csv")"
echo "suites the shortcut inferred infeasible, and their exhaustive status:"
awk -F, 'NR == FNR {status[$1] = $21; next} $21 == "inferred-infeasible" {print "  " $1 ": " status[$1]}' \
  "$OUT/exhaustive/suites.csv" "$OUT/monotone/suites.csv"
