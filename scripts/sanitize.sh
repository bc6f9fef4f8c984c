#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in its own build
# directory (build-sanitize/), so it never mixes with the normal build. Any report fails the run:
# UBSan halts on the first finding, ASan on the first error, LeakSanitizer at exit.
#   bash scripts/sanitize.sh            # configure, build (tests only, no benchmarks), run ctest
#   bash scripts/sanitize.sh -L config  # extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${NAVTUNE_SANITIZE_BUILD_DIR:-build-sanitize}"
# -O1, as the sanitizers recommend (results stay bit-identical: no fast-math, no FMA contraction).
# GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function) once
# the sanitizers instrument it, so that one warning is not an error here.
FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -Wno-maybe-uninitialized"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DNAVTUNE_BUILD_TESTS=ON -DNAVTUNE_BUILD_BENCH=OFF -DNAVTUNE_WERROR=ON -DCMAKE_CXX_FLAGS="$FLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
