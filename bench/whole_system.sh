#!/usr/bin/env bash
# Benchmark of the whole coupled system (not a test; issue 15 "Performance", issue 18 goal 3):
# cases/whole_system/crh380a_8car_viaduct_catenary_350kmh.yaml — the 8-car multibody EMU on the
# slab-track viaduct with sliding windows, one pantograph on car 4 under the catenary — for a
# short crossing on 1 and 2 threads. Prints per run the wall time per simulated second (whole
# process, start-up included, and the time loop alone), peak memory, and the split by component
# from the run's own timers (results.h5, `hstsim report --json` run.time_by_component).
#   bench/whole_system.sh [DURATION=0.2] [THREADS="1 2"] [CASE=cases/whole_system/crh380a_8car_viaduct_catenary_350kmh.yaml]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${HSTSIM_BUILD_DIR:-$root/build}
duration=${1:-0.2}
threads_list=${2:-"1 2"}
case_file=${3:-$root/cases/whole_system/crh380a_8car_viaduct_catenary_350kmh.yaml}
bash "$root/scripts/build.sh" >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf "%-7s %-12s %-12s %-9s %s\n" threads "wall/sim s" "loop/sim s" "peak MiB" "split (advance+exchange, s): components"
for th in $threads_list; do
  dir="$out/t${th}"
  /usr/bin/time -f "%e %M" -o "$out/time" env OMP_NUM_THREADS="$th" OPENBLAS_NUM_THREADS=1 "$build/bin/hstsim" run "$case_file" -q --threads "$th" -o "$dir" \
    --set simulation.duration="$duration" --set checkpoint.interval="$duration" 2>/dev/null
  "$build/bin/hstsim" report "$dir/results.h5" --json > "$dir.json"
  /usr/bin/python3 - "$dir.json" "$out/time" "$th" "$duration" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["run"]
wall, peak_kib = map(float, open(sys.argv[2]).read().split())
th, d = int(sys.argv[3]), float(sys.argv[4])
split = r.get("time_by_component", {})
parts = "  ".join(f"{k} {v['advance_s'] + v['exchange_s']:.2f}" for k, v in split.items())
print(f"{th:<7d} {wall / d:<12.2f} {r['wall_time_s'] / d:<12.2f} {peak_kib / 1024:<9.0f} {parts}")
PY
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores; $(lscpu | sed -n 's/^Model name: *//p')"
