#!/usr/bin/env bash
# The MPI tests (CTest runs each case): navtune under `mpirun --oversubscribe -np N` must write
# byte for byte what one process writes, and a job that loses a rank must resume to the same
# files. Every run gets its own directory holding copies of the configurations, so that the paths
# the outputs name (the study file as given, --out) are the same in every run.
#   run_mpi_test.sh NAVTUNE SOURCE_DIR WORK_DIR CASE
# CASE: select-2, select-3, select-metric-2, tune-2, tune-3, tune-resume, simulate-on-root, resume-after-failure,
#       resume-after-kill, refused-out
set -euo pipefail
NAVTUNE="$1" SOURCE="$2" WORK="$3" CASE="$4"
# CI runs as root; Open MPI refuses root without both of these.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# One machine, no network needed: shared memory and loopback only.
export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
rm -rf "$WORK/$CASE"
mkdir -p "$WORK/$CASE"
cd "$WORK/$CASE"

# A directory with the test configurations, named $1.
fresh() {
  mkdir "$1"
  cp "$SOURCE"/tests/mpi/*.yaml "$1/"
  cp "$SOURCE/configs/filters/selection-template.yaml" "$1/filter.yaml"
  cp "$SOURCE/configs/filters/paper-imu-dvl.yaml" "$1/study-filter.yaml"
}
mpi() { local n="$1"; shift; mpirun --oversubscribe -np "$n" "$NAVTUNE" "$@"; }
same() {  # identical trees, and not trivially so
  [ -n "$(ls -A "$1")" ] || { echo "FAIL: $1 is empty" >&2; exit 1; }
  diff -r "$1" "$2" >&2 || { echo "FAIL: $1 and $2 differ" >&2; exit 1; }
}

case "$CASE" in
  select-2 | select-3)
    fresh one && (cd one && "$NAVTUNE" select selection.yaml --out out -q)
    fresh many && (cd many && mpi "${CASE#select-}" select selection.yaml --out out -q)
    [ -f one/out/suites/imu-mems.dvl-d1.usbl-none.depth-p.surface_fix-none/tuned.yaml ] || { echo "FAIL: no tuned suite" >&2; exit 1; }
    same one/out many/out
    ;;
  select-metric-2)
    # A CEP95 target: the outcomes carry the pooled accuracy, which the ranks send with a suite.
    fresh one && sed -i 's/target: {horizontal_mse: 1.0}/target: {metric: cep95, max: 1.5}/' one/selection.yaml
    (cd one && "$NAVTUNE" select selection.yaml --out out -q)
    fresh many && cp one/selection.yaml many/selection.yaml && (cd many && mpi 2 select selection.yaml --out out -q)
    grep -q cep95 one/out/outcomes.csv || { echo "FAIL: no accuracy columns" >&2; exit 1; }
    same one/out many/out
    ;;
  tune-2 | tune-3)
    fresh one && (cd one && "$NAVTUNE" tune study.yaml --out out -q)
    fresh many && (cd many && mpi "${CASE#tune-}" tune study.yaml --out out -q)
    same one/out many/out
    ;;
  tune-starts-2 | tune-starts-3)
    # Four starts (the configured one on every rank, then three perturbed spread over the ranks:
    # unevenly on 2, one each on 3): every start's outcome and the chosen one, the evaluation log
    # and the report are what one process writes.
    fresh one && printf 'starts: {count: 4, spread: 1.0, seed: 7}\n' >> one/study.yaml
    (cd one && "$NAVTUNE" tune study.yaml --out out -q)
    fresh many && cp one/study.yaml many/study.yaml && (cd many && mpi "${CASE#tune-starts-}" tune study.yaml --out out -q)
    grep -q 'origin: perturbed' one/out/tuned.yaml || { echo "FAIL: no perturbed start recorded" >&2; exit 1; }
    same one/out many/out
    ;;
  simulate-on-root)
    # A command the ranks do not share runs on rank 0 alone: two copies would both write the log.
    fresh one && (cd one && "$NAVTUNE" simulate scenario.yaml --seed 3 --out log -q)
    fresh many && (cd many && mpi 2 simulate scenario.yaml --seed 3 --out log -q)
    same one/log many/log
    ;;
  tune-resume)
    # A study interrupted halfway (its evaluation log cut in the middle of a line), resumed by a
    # 2-rank job: the root reads the log and sends it to the other rank; both retrace it.
    fresh one && (cd one && "$NAVTUNE" tune study.yaml --out out -q)
    fresh many && (cd many && "$NAVTUNE" tune study.yaml --out out -q)
    total=$(wc -c <many/out/evaluations.csv)
    head -c $((total / 2)) one/out/evaluations.csv >many/out/evaluations.csv
    rm many/out/tuned.yaml many/out/filter.yaml many/out/ekf.yaml many/out/report.md
    (cd many && mpi 2 tune study.yaml --out out -q --resume)
    same one/out many/out
    ;;
  resume-after-failure | resume-after-kill)
    fresh one && (cd one && "$NAVTUNE" select selection.yaml --out out -q)
    fresh many
    # Rank 1 fails on its first suite: by an error it reports, or dying without a word.
    mode=""
    [ "$CASE" = resume-after-kill ] && mode=":exit"
    set +e
    (cd many && NAVTUNE_TEST_FAIL_RANK="1:0$mode" mpi 2 select selection.yaml --out out -q) 2>err.txt
    status=$?
    set -e
    cat err.txt >&2
    [ "$status" -ne 0 ] || { echo "FAIL: the job did not fail" >&2; exit 1; }
    if [ "$CASE" = resume-after-failure ]; then
      grep -q "rank 1 failed on suite imu-mems.dvl-none.usbl-none.depth-p.surface_fix-drone: failure injected" err.txt ||
        { echo "FAIL: the error does not name the failed rank and suite" >&2; exit 1; }
    fi
    # The journal holds complete lines only: its header and rank 0's first suite (decided in order).
    lines=$(wc -l <many/out/outcomes.csv)
    [ "$lines" -ge 2 ] && [ "$lines" -le 3 ] || { echo "FAIL: outcomes.csv has $lines lines" >&2; exit 1; }
    [ -z "$(tail -c 1 many/out/outcomes.csv)" ] || { echo "FAIL: outcomes.csv ends mid-line" >&2; exit 1; }
    # Resumed with MPI after an error, by one process after a kill (then a 2-rank run removes
    # the scratch directory the killed rank 0 left).
    if [ "$CASE" = resume-after-failure ]; then
      (cd many && mpi 3 select selection.yaml --out out -q --resume)
    else
      left=$(ls -d "${TMPDIR:-/tmp}"/navtune-select-*-rank0 2>/dev/null | while read -r d; do
        pid=${d##*navtune-select-}; pid=${pid%-rank0}; kill -0 "$pid" 2>/dev/null || echo "$d"; done)
      (cd many && "$NAVTUNE" select selection.yaml --out out -q --resume)
      fresh again && (cd again && mpi 2 select selection.yaml --out out -q)
      for d in $left; do [ ! -e "$d" ] || { echo "FAIL: $d was not removed" >&2; exit 1; }; done
    fi
    # The report counts the suites read back from the first run; everything else is identical.
    sed -i 's/^| 4 | 3 | [0-9]* |/| 4 | 3 | N |/' one/out/README.md many/out/README.md
    grep -q '^| 4 | 3 | N |' many/out/README.md || { echo "FAIL: the counts row is not where expected" >&2; exit 1; }
    same one/out many/out
    ;;
  refused-out)
    # An --out the root refuses (a user's directory) ends every rank with exit 2, no MPI_Abort.
    fresh many && mkdir many/mine && echo "my notes" >many/mine/notes.md
    set +e
    (cd many && mpi 2 select selection.yaml --out mine -q) 2>err.txt
    status=$?
    set -e
    cat err.txt >&2
    [ "$status" -eq 2 ] || { echo "FAIL: exit $status, expected 2" >&2; exit 1; }
    grep -q "the directory holds files navtune did not write" err.txt || { echo "FAIL: no refusal" >&2; exit 1; }
    ! grep -q "MPI_ABORT" err.txt || { echo "FAIL: the ranks were aborted" >&2; exit 1; }
    [ "$(cat many/mine/notes.md)" = "my notes" ] && [ "$(ls -A many/mine)" = "notes.md" ] ||
      { echo "FAIL: the user's directory changed" >&2; exit 1; }
    ;;
  *)
    echo "unknown case $CASE" >&2
    exit 2
    ;;
esac
echo "PASS: $CASE"
