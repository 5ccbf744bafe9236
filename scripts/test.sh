#!/usr/bin/env bash
# The whole default test suite on a fresh Debian 12 machine: install what is missing, build,
# run every test except those labelled "long" (run those with: ctest --test-dir build -L long).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${HSTSIM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh" -DHSTSIM_BUILD_TESTS=ON
ctest --test-dir "$build" -LE long --output-on-failure -j "$(nproc)" "$@"
