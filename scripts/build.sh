#!/usr/bin/env bash
# Configures and builds hstsim in build/ (Release). Extra arguments go to CMake's configure
# step, e.g. scripts/build.sh -DHSTSIM_SANITIZE=ON. Used by quickstart.sh and test.sh.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${HSTSIM_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=${HSTSIM_BUILD_TYPE:-Release} "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
