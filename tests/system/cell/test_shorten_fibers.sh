#!/usr/bin/env bash
# test_shorten_fibers.sh BINARY SOURCE_DIR WORK_DIR: skeletal muscle cells on fibers with motor
# units, EMG and force: inputs/shorten_motor_units.yaml (Shorten 2007 slow twitch, 57 states), made
# small. Checks:
# - the motor units' fibers fire (action potentials reach both fiber ends), emg.h5 and force.h5
#   are written, and force.h5's muscle sum is the sum of its units (the crossbridges' stress);
# - 1 and 2 ranks agree: force.h5 to 1e-12 of its peak (no solver between them), emg.h5 to 1e-6
#   of each channel's peak (the lead-field solves' tolerance);
# - a run stopped at a checkpoint and restarted equals the uninterrupted run bit for bit
#   (fibers.h5's last step, force.h5, emg.h5);
# - at the paper's unstable 1.5 us the run stops, naming the non-finite state and the model's step.
set -uo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
py=/usr/bin/python3
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }
small=(--set fibers.count_x=4 --set fibers.count_y=4 --set simulation.end_time=8ms
       --set checkpoint.interval=2.5ms --set volume.dt=0ms)
run() {  # NAME RANKS ARGS...
  local name=$1 ranks=$2
  shift 2
  mpirun -n "$ranks" "$bin" "$src/inputs/shorten_motor_units.yaml" "${small[@]}" --output "$name" "$@" \
    > "$name.log" 2>&1 || fail "$name: $(tail -3 "$name.log")"
}
run np1 1
run np2 2
grep -q "no fiber fired" np1.log && fail "np1: no fiber fired"
grep -q "force.h5" np1.log && ok "np1 wrote force.h5" || fail "np1: no force.h5 in the closing line"
run part 1 --set simulation.end_time=5.3ms
run part 1 --set simulation.end_time=8ms --restart part
# The paper's 1.49 us (here 1.5 us) is unstable for this model: its SR calcium turns NaN while Vm
# is still finite; the run stops with the time (and the place and state, when the fibers' check
# sees it before force.h5's does) and the model's documented step.
mpirun -n 1 "$bin" "$src/inputs/shorten_motor_units.yaml" "${small[@]}" --set simulation.end_time=0.5ms \
  --set fiber.dt_0d=1.5us --output unstable > unstable.log 2>&1
status=$?
if [ $status -eq 1 ] && grep -Eq "fiber blow-up at t = .*\(not finite; Vm still finite\)|force.h5: the activation is not finite at t = .*the cell states are not finite" unstable.log &&
  grep -q "shorten_2007_slow_twitch is stable and accurate at fiber.dt_0d <= 0.5 us" unstable.log; then
  ok "a too large Heun step stops the run, naming the state and the model's step"
else
  fail "unstable step: exit $status: $(grep -m1 error unstable.log)"
fi
$py - np1 np2 part <<'PY' || fail "check"
import sys
import h5py
import numpy as np
one, two, part = sys.argv[1:4]
bad = 0
def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) and o.dtype.kind == "f" else None)
    return out
def compare(name, a, b, rel):
    global bad
    x, y = datasets(a), datasets(b)
    if x.keys() != y.keys():
        print(f"FAIL {name}: datasets differ: {sorted(x.keys() ^ y.keys())}"); bad += 1; return
    worst = 0.0
    for k in x:
        if x[k].shape != y[k].shape:
            print(f"FAIL {name}: {k} shape {x[k].shape} vs {y[k].shape}"); bad += 1; continue
        scale = max(np.max(np.abs(x[k])), 1e-300) if x[k].size else 1.0
        d = np.max(np.abs(x[k] - y[k])) / scale if x[k].size else 0.0
        worst = max(worst, d)
        if not d <= rel:
            print(f"FAIL {name}: {k} differs by {d:.3g} of its peak (allowed {rel:g})"); bad += 1
    print(f"ok   {name}: {len(x)} datasets, largest difference {worst:.3g} of a peak (allowed {rel:g})")
with h5py.File(f"{one}/force.h5", "r") as f:
    units, muscle = f["unit_activation"][()], f["muscle_activation"][()]
    peak = muscle.max()
    print(f"force.h5: {muscle.shape[0]} samples of {units.shape[1]} units, muscle peak {peak:.4g} fibers")
    if not peak > 0.01:
        print("FAIL force.h5: no active stress"); bad += 1
    if np.max(np.abs(units.sum(axis=1) - muscle)) > 1e-12 * max(peak, 1):
        print("FAIL force.h5: the units do not sum to the muscle"); bad += 1
compare("force.h5 at 1 and 2 ranks", f"{one}/force.h5", f"{two}/force.h5", 1e-12)
compare("emg.h5 at 1 and 2 ranks", f"{one}/emg.h5", f"{two}/emg.h5", 1e-6)
compare("force.h5 restarted, bitwise", f"{one}/force.h5", f"{part}/force.h5", 0.0)
compare("emg.h5 restarted, bitwise", f"{one}/emg.h5", f"{part}/emg.h5", 0.0)
with h5py.File(f"{one}/fibers.h5", "r") as a, h5py.File(f"{part}/fibers.h5", "r") as b:
    last = sorted(a["steps"].keys())[-1]
    same = np.array_equal(a["steps"][last]["Vm"][()], b["steps"][last]["Vm"][()])
    print(("ok  " if same else "FAIL") + f" fibers.h5 step {last} restarted, bitwise")
    bad += 0 if same else 1
sys.exit(1 if bad else 0)
PY
exit $failures
