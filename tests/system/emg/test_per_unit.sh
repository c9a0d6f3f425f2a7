#!/usr/bin/env bash
# test_per_unit.sh BINARY SOURCE_DIR WORK: each unit's own signal (electrodes.per_unit) on the demo
# muscle made small (7 x 7 fibers, 6 motor units, firings from CSV): a mixed run on 1 and 2 ranks and
# the run of one unit alone; check_per_unit.py says what is checked.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
check=$src/tests/system/emg/check_per_unit.py
end=$(/usr/bin/python3 "$check" firings "$work")
for run in mixed:2:mixed alone:2:alone mixed_np1:1:mixed; do
  IFS=: read -r name np csv <<<"$run"
  "$src/tests/support/mpirun.sh" "$np" "$bin" "$src/inputs/demo.yaml" --output "$work/$name" \
    --set fibers.count_x=7 --set fibers.count_y=7 --set motor_units.count=6 --set electrodes.per_unit=true \
    --set motor_units.firings.source=csv --set "motor_units.firings.file=$work/$csv.csv" \
    --set simulation.end_time="$end" --set fiber.dt_splitting=12us --set fiber.dt_0d=6us --set fiber.dt_1d=12us \
    --set volume.dt=0 --set output.fibers=false --set output.interval=1ms >/dev/null
done
/usr/bin/python3 "$check" check "$work"
