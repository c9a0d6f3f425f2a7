"""check_per_unit.py firings WORK | check WORK

Each motor unit's own signal (emg.h5 /per_unit/phi_e, electrodes.per_unit: true), from three runs
of the demo muscle made small (test_per_unit.sh):
  mixed      all 6 units fire (unit U three times, the others at random), 2 ranks;
  mixed_np1  the same on 1 rank;
  alone      unit U's firings only, 2 ranks.
Checked at every electrode (needle and grid):
  1. the units' signals (plus the row of fibers without a unit) sum to /phi_e to rounding
     (1e-9 of the peak), on 1 and on 2 ranks;
  2. unit U's signal in the mixed run equals the whole signal of the run where U fires alone
     (the fibers do not interact, phi_e is linear in Vm): within 2e-5 of its peak. U's own signal
     is the same in both runs to 1e-14; what remains (measured 4e-6) is the other, silent units'
     share of the alone run: their fibers drift slowly from the reference -75 mV (the model's
     initial state is not exactly its rest), and that drift, zero in the sum over all fibers, is
     not zero unit by unit;
  3. the per-unit signals are the same on 1 and 2 ranks (to the lead-field tolerance, 1e-6 of the
     peak), and the test can fail: U's signal differs from the total of the mixed run by more than
     10 % of the peak (the others are active).
"""
import os
import sys

import h5py
import numpy as np
from firing_trains import background_firings, write_firing_csvs

U, UNITS = 5, 6
T0, PERIOD, N = 1.008, 6.0, 3
END = T0 + (N - 1) * PERIOD + 8.0


def write_firings(work):
    rng = np.random.default_rng(5)
    others = background_firings(rng, UNITS - 1, END, 4.0, (4.0, 7.0))
    own = [(U, T0 + k * PERIOD) for k in range(N)]
    write_firing_csvs(work, (("alone", own), ("mixed", own + others)))
    print(f"{END:.3f}ms")


def read(run):
    with h5py.File(run + "/emg.h5", "r") as f:
        return f["phi_e"][()], f["per_unit/phi_e"][()]


def check(work):
    total, units = read(os.path.join(work, "mixed"))
    total1, units1 = read(os.path.join(work, "mixed_np1"))
    alone, _ = read(os.path.join(work, "alone"))
    assert units.shape == (total.shape[0], UNITS + 1, total.shape[1]), units.shape
    peak = np.max(np.abs(total))
    for name, t, u in (("2 ranks", total, units), ("1 rank", total1, units1)):
        err = np.max(np.abs(u.sum(axis=1) - t)) / peak
        print(f"sum of the units' signals - phi_e ({name}): {err:.2e} of the peak {peak:.3f} mV")
        assert err < 1e-9, err
    own = units[:, U, :]
    err = np.max(np.abs(own - alone)) / np.max(np.abs(alone))
    print(f"unit {U} in the mixed run - unit {U} fired alone: {err:.2e} of its peak {np.max(np.abs(alone)):.3f} mV")
    assert err < 2e-5, err
    ranks = np.max(np.abs(units - units1)) / peak
    print(f"per-unit signals, 2 ranks - 1 rank: {ranks:.2e} of the peak")
    assert ranks < 1e-6, ranks
    others = np.max(np.abs(own - total)) / peak
    print(f"unit {U}'s signal - the whole signal: {others:.2f} of the peak (the test can fail)")
    assert others > 0.1, others
    print("ok")


if __name__ == "__main__":
    write_firings(sys.argv[2]) if sys.argv[1] == "firings" else check(sys.argv[2])
