#!/usr/bin/env bash
# Benchmark (not a test): the 8-car traction start (cases/traction/traction_start_8car.yaml) on
# one thread, wall time per simulated second with the torque-source motors (whole start, 750 s
# simulated) and with the dq induction motors under FOC (first 60 s of the same start).
#   bench/traction_start.sh [REPEAT=1]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
repeat=${1:-1}
case_file=$root/cases/traction/traction_start_8car.yaml
echo "== torque source, 1 ms"
bash "$root/bench/run_case.sh" "$case_file" "$repeat"
echo "== induction motor (dq, FOC), 1 ms, 60 s"
bash "$root/bench/run_case.sh" "$case_file" "$repeat" --set longitudinal_train.traction.drive.motor_model=induction_foc --set simulation.duration=60
echo "== induction motor (dq, FOC), 0.2 ms, 60 s"
bash "$root/bench/run_case.sh" "$case_file" "$repeat" --set longitudinal_train.traction.drive.motor_model=induction_foc --set simulation.duration=60 --set longitudinal_train.time_step=2e-4
