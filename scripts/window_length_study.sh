#!/usr/bin/env bash
# The sliding window's length against a fixed long window (docs/validation.md, "Rail modes and
# the window length"): the 8-car viaduct case, 1 s, rear wheelset at 55 m, variants of the
# window boundary and slabs per shift; prints each variant's maxima over t = 0.5-1.0 s relative
# to the fixed 63-slab window over all spans. Not a test (≈ 5 min of CPU).
#   scripts/window_length_study.sh [OUT_DIR=/tmp/window_length_study]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${HSTSIM_EXE:-$root/build/bin/hstsim}
out=${1:-/tmp/window_length_study}
case_file=$root/cases/train_track_bridge/crh380a_8car_viaduct_350kmh.yaml
common=(--set simulation.duration=1.0 --set multibody_train.start=240 --set checkpoint.interval=0.5)
declare -A variant=(
  [A20]="--set track.window.boundary=20 --set track.start=34.75 --set track.slab_count=38"
  [B30]="--set track.window.boundary=30 --set track.start=21.75 --set track.slab_count=41"
  [C45]="--set track.window.boundary=45 --set track.start=8.75 --set track.slab_count=46"
  [D20x5]="--set track.window.boundary=20 --set track.start=34.75 --set track.slab_count=42 --set track.window.slabs_per_shift=5"
  [R]="--set track.window.sliding=false --set track.start=2.25 --set track.slab_count=63"
)
mkdir -p "$out"
for k in R A20 B30 C45 D20x5; do
  # shellcheck disable=SC2086
  OPENBLAS_NUM_THREADS=1 "$exe" run "$case_file" -q --threads 1 --overwrite -o "$out/$k" "${common[@]}" ${variant[$k]}
done
python3 "$root/scripts/window_length_study.py" "$out" R A20 B30 C45 D20x5
