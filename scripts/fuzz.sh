#!/usr/bin/env bash
# libFuzzer on every parser family (YAML configurations, the manifest, CSV logs, ROS 1 bags, MCAP,
# rosbag2 sqlite3 storage and metadata.yaml), with ASan and
# UBSan, for a bounded time each; built with Debian's clang in its own directory (build-fuzz/).
#   bash scripts/fuzz.sh            # 20 s per target
#   bash scripts/fuzz.sh 600        # 10 minutes per target
# The corpora grow in build-fuzz/corpus/<target>/ (seeded from the repository's own files and a
# simulated log); a finding is written as build-fuzz/crash-* and makes the script fail.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET="${1:-20}"
BUILD_DIR="${NAVTUNE_FUZZ_BUILD_DIR:-build-fuzz}"
for p in clang libclang-rt-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev
    break
  fi
done
FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-DNDEBUG" -DCMAKE_CXX_FLAGS="$FLAGS" -DNAVTUNE_BUILD_TESTS=OFF \
  -DNAVTUNE_BUILD_BENCH=OFF -DNAVTUNE_BUILD_FUZZERS=ON >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)" --target fuzz_yaml_config fuzz_manifest fuzz_csv_log \
  fuzz_ros1_bag fuzz_mcap fuzz_db3 fuzz_rosbag2_metadata navtune

corpus="$BUILD_DIR/corpus"
mkdir -p "$corpus/yaml_config" "$corpus/manifest" "$corpus/csv_log" "$corpus/ros1_bag" "$corpus/mcap" "$corpus/db3" \
  "$corpus/rosbag2_metadata"
cp tests/data/recordings/test2.bag "$corpus/ros1_bag/"
cp tests/data/recordings/ros2_test2_*.mcap "$corpus/mcap/"
cp tests/data/recordings/ros2_test2/ros2_test2_0.db3 "$corpus/db3/"
cp tests/data/recordings/ros2_test2/metadata.yaml "$corpus/rosbag2_metadata/"
find configs tuning/studies -name '*.yaml' -exec cp {} "$corpus/yaml_config/" \;
seed_log="$BUILD_DIR/seed-log"
if [ ! -d "$seed_log" ]; then "$BUILD_DIR/navtune" simulate configs/scenarios/paper.yaml --seed 1 -q --out "$seed_log"; fi
cp "$seed_log/manifest.yaml" "$corpus/manifest/"
for f in "$seed_log"/*.csv; do head -n 40 "$f" >"$corpus/csv_log/$(basename "$f")"; done

status=0
for t in yaml_config manifest csv_log ros1_bag mcap db3 rosbag2_metadata; do
  echo "fuzz: $t for $SECONDS_PER_TARGET s" >&2
  if ! (cd "$BUILD_DIR" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "./tests/fuzz/libfuzzer/fuzz_$t" -max_total_time="$SECONDS_PER_TARGET" -rss_limit_mb=4096 -max_len=1048576 \
        -timeout=20 -print_final_stats=1 "corpus/$t" 2>"fuzz-$t.log"); then
    echo "fuzz: $t found a problem; see $BUILD_DIR/fuzz-$t.log and $BUILD_DIR/crash-*" >&2
    tail -n 40 "$BUILD_DIR/fuzz-$t.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$BUILD_DIR/fuzz-$t.log" | tail -n 2 >&2
  fi
done
exit $status
