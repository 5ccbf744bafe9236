#!/usr/bin/env bash
# The characteristic-wind-curve benchmark of issue 16: `hstsim cwc` on cases/crosswind/cwc_crh380a.yaml
# (the CRH380A-like car, example head table), 4 speeds (200, 250, 300, 350 km/h) x 1 wind angle
# (90 deg), on 2 processes: bench/cwc.sh [METHOD=quasi-static] [JOBS=2].
# Prints the wall time of the whole curve, and per point its evaluations (runs) and wall time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
method=${1:-quasi-static}
jobs=${2:-2}
bin=${HSTSIM_BIN:-$root/build/bin/hstsim}
out=$(mktemp -d /tmp/hstsim_bench_cwc.XXXXXX)
start=$(date +%s.%N)
"$bin" cwc "$root/cases/crosswind/cwc_crh380a.yaml" --speeds 55.5556,69.4444,83.3333,97.2222 --wind-angles 90 \
  --method "$method" -j "$jobs" --no-plot -o "$out"
end=$(date +%s.%N)
/usr/bin/python3 - "$out/cwc.json" "$start" "$end" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
wall = float(sys.argv[3]) - float(sys.argv[2])
runs = [p["evaluations"] for p in j["points"]]
per = [p["wall_time_s"] for p in j["points"]]
print(f"cwc {j['method']}: {len(runs)} points, {j['jobs']} jobs: wall {wall:.1f} s (process start included), "
      f"runs per point {min(runs)}-{max(runs)} (mean {sum(runs)/len(runs):.1f}), "
      f"seconds per point {min(per):.1f}-{max(per):.1f} (mean {sum(per)/len(per):.1f}), "
      f"seconds per run {sum(per)/sum(runs):.2f}")
PY
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) (2-core VM shared with other builds)"
rm -rf "$out"
