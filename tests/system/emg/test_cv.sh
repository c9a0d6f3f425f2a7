#!/usr/bin/env bash
# test_cv.sh BINARY SOURCE_DIR WORK: the conduction velocity estimated from an HD-EMG grid's channels
# along the fibers (scripts/plot_emg.py: cross-correlation delay of neighbouring single-differential
# channels) against the fibers' own from two probes on one fiber: one motor unit (all 49 fibers of
# an 8 cm muscle under 2 mm of fat) fires once at its innervation zone (the middle, spread 2 %); an
# 8 x 3 grid at 5 mm lies between the zone and the fiber end. Within 5 %.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
printf 'mu,time\n0,0.5\n' >"$work/firing.csv"
"$src/tests/support/mpirun.sh" 2 "$bin" "$src/inputs/demo.yaml" --output "$work/run" \
  --set geometry.length=8.01cm --set fibers.elements=801 --set fibers.count_x=7 --set fibers.count_y=7 \
  --set motor_units.count=1 --set motor_units.innervation.spread=2% \
  --set motor_units.firings.source=csv --set "motor_units.firings.file=$work/firing.csv" \
  --set "electrodes.grids=[{name: top, face: y+, rows: 8, columns: 1, spacing: 5 mm, centre: [0 cm, 5.75 cm]}]" \
  --set "fiber.probes=[{i: 3, j: 3, position: 0.6}, {i: 3, j: 3, position: 0.8}]" \
  --set simulation.end_time=24ms --set fiber.dt_splitting=12us --set fiber.dt_0d=6us --set fiber.dt_1d=12us \
  --set volume.dt=0 --set output.fibers=false --set output.interval=1ms >/dev/null
/usr/bin/python3 - "$src/scripts" "$work/run" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import h5py
import numpy as np
import plot_emg
run = sys.argv[2]
with h5py.File(run + "/emg.h5", "r") as f:
    t, mono = f["time"][()], f["grids/0/phi_e"][()]
estimates = [plot_emg.conduction_velocity(t, mono[:, :, c], 0.5, innervation_row=0) for c in range(mono.shape[2])]
cv = float(np.median([e for e, _ in estimates]))
true = plot_emg.probe_cv(run)
print(f"grid estimate {cv:.3f} m/s ({estimates}), fibers {true:.3f} m/s: {100 * (cv / true - 1):+.1f} %")
assert abs(cv / true - 1) < 0.05
PY
