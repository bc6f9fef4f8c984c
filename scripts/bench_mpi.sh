#!/usr/bin/env bash
# Parallel efficiency of `mpirun -np 2 navtune select` on the paper-mission selection
# (configs/selection/paper.yaml, the default before the one-hour survey) with pruning off
# (all 81 suites tuned, so the work is the same whatever the order): one process with one
# thread, then two ranks with one thread each, in one run; prints both times, the speed-up and
# the efficiency (speed-up / 2), and checks that both wrote the same files.
#   bash scripts/bench_mpi.sh [OUT]            (default OUT: out/bench-mpi)
#   BENCH_MPI_BUDGET=reduced bash scripts/bench_mpi.sh
# BENCH_MPI_BUDGET=reduced uses scripts/check_monotone.sh's budget (10 Ipopt iterations, 2
# training and 6 validation seeds, periods 20 and 80 s) so that a run takes minutes, not an hour.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${NAVTUNE_BUILD_DIR:-build}"
OUT="${1:-out/bench-mpi}"
rm -rf "$OUT"
mkdir -p "$OUT"
# As root (CI, containers) Open MPI wants both of these.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# The variant lives beside the selection so that its relative paths still resolve.
variant=configs/selection/.bench-mpi.yaml
trap 'rm -f "$variant"' EXIT
edits=(-e "s/^name: paper/name: paper-no-pruning/" -e "s/^search: .*/search: {prune: false, monotone_shortcut: false}/")
if [ "${BENCH_MPI_BUDGET:-full}" = reduced ]; then
  edits+=(-e "s/^optimizer: .*/optimizer: {name: ipopt, max_iterations: 10, max_evaluations: 200}/"
          -e "s/^training_seeds: .*/training_seeds: {first: 101, count: 2}/"
          -e "s/^validation_seeds: .*/validation_seeds: {first: 1001, count: 6}/"
          -e "s/^period_search: .*/period_search: {method: grid, candidates: [20, 80]}/")
fi
sed "${edits[@]}" configs/selection/paper.yaml >"$variant"
seconds() { local start=$SECONDS; "$@" >/dev/null; echo $((SECONDS - start)); }
# Same relative --out in both runs (the files name it): each runs in its own directory.
mkdir -p "$OUT/one" "$OUT/two"
root=$PWD
one=$(cd "$OUT/one" && seconds "$root/$BUILD_DIR/navtune" select "$root/$variant" --out out -q --threads 1)
two=$(cd "$OUT/two" && seconds mpirun --oversubscribe -np 2 "$root/$BUILD_DIR/navtune" select "$root/$variant" --out out -q --threads 1)
if diff -r "$OUT/one/out" "$OUT/two/out" >/dev/null; then same="identical"; else same="DIFFERENT"; fi
awk -v one="$one" -v two="$two" -v same="$same" 'BEGIN {
  printf "default selection, pruning off: 1 process %d s, 2 ranks %d s: speed-up %.2f, parallel efficiency %.0f %% (outputs %s)\n",
         one, two, one / two, 100 * one / (2 * two), same }'
[ "$same" = identical ]
