#!/usr/bin/env bash
# The vehicle benchmark with the flexible carbody (three modes): cases/vehicle_crh380a_flexible_350kmh.yaml,
# otherwise as bench/vehicle.sh: bench/vehicle_flexible.sh [REPEAT=3] [extra hstsim run arguments].
root=$(cd "$(dirname "$0")/.." && pwd)
exec bash "$root/bench/run_case.sh" "$root/cases/vehicle_crh380a_flexible_350kmh.yaml" "$@"
