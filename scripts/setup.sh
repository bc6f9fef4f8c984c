#!/usr/bin/env bash
# Installs everything navtune needs on Debian 12 (toolchain included) and builds it.
# Idempotent: packages already present are not reinstalled; the build is incremental.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  ca-certificates g++ cmake ninja-build pkg-config git clang-format
  libeigen3-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  coinor-libipopt-dev libnlopt-cxx-dev
  openmpi-bin libopenmpi-dev
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libtf2-msgs-dev
  pluginlib-dev libclass-loader-dev librcpputils-dev librcutils-dev
  libbz2-dev libsqlite3-dev libzstd-dev liblz4-dev libfastcdr-dev libgeographiclib-dev
  gnuplot-nox
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

BUILD_DIR="${NAVTUNE_BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DNAVTUNE_BUILD_TESTS=ON -DNAVTUNE_BUILD_BENCH=ON -DNAVTUNE_WERROR=ON >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
