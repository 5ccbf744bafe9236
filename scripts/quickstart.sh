#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, run the shipped
# quickstart case and print its key results.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${HSTSIM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh"
out=${HSTSIM_QUICKSTART_OUT:-$root/results/quickstart}
"$build/bin/hstsim" run "$root/cases/quickstart.yaml" -o "$out" --overwrite
echo
"$build/bin/hstsim" report "$out/results.h5"
echo
echo "HDF5 results: $out/results.h5"
