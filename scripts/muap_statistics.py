#!/usr/bin/python3
"""The MUAP amplitudes and durations of a run with per-unit signals (docs/volume.md's table).

muap_statistics.py DIR [--from MS]

Reads DIR/muaps.h5 (scripts/emg_outputs.py; its /mean_muaps need electrodes.per_unit) and
DIR/emg.h5. Per unit with firings: the needle's MUAP peak-to-peak [mV] and duration (where |MUAP|
exceeds 5 % of its peak) [ms], and the same for the unit's largest single-differential (bipolar)
channel of the first grid; then the compound signal's RMS from --from (default 150 ms, the
plateau of inputs/contraction.yaml) at the needle and every bipolar channel. Prints medians and
ranges.
"""
import argparse
import os

import h5py
import numpy as np


def duration(w, dt, fraction=0.05):
    a = np.abs(w)
    idx = np.flatnonzero(a >= fraction * a.max())
    return (idx[-1] - idx[0]) * dt if idx.size else 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory")
    parser.add_argument("--from", dest="start", type=float, default=150.0)
    args = parser.parse_args()
    with h5py.File(os.path.join(args.directory, "muaps.h5"), "r") as f:
        if "mean_muaps" not in f:
            raise SystemExit("muaps.h5 has no mean_muaps: run with electrodes.per_unit: true")
        m, used, tw = f["mean_muaps"][()], f["firings_used"][()], f["window_time"][()]
        isolated = f["firings_isolated"][()]
    with h5py.File(os.path.join(args.directory, "emg.h5"), "r") as e:
        grid, row, col = e["electrodes/grid"][()], e["electrodes/row"][()], e["electrodes/column"][()]
        t, phi = e["time"][()], e["phi_e"][()]
    dt = tw[1] - tw[0]
    needle = np.flatnonzero(grid < 0)[0]
    sel = np.flatnonzero(grid == 0)
    R, C = row[sel].max() + 1, col[sel].max() + 1
    rows = {"needle MUAP p2p [mV]": [], "needle MUAP duration [ms]": [],
            "bipolar MUAP p2p [mV]": [], "bipolar MUAP duration [ms]": []}
    for u in np.flatnonzero(used > 0):
        w = m[u, :, needle]
        rows["needle MUAP p2p [mV]"].append(np.ptp(w))
        rows["needle MUAP duration [ms]"].append(duration(w, dt))
        bip = np.diff(m[u][:, sel].reshape(len(tw), R, C), axis=1)
        p2p = np.ptp(bip, axis=0)
        r, c = np.unravel_index(np.argmax(p2p), p2p.shape)
        rows["bipolar MUAP p2p [mV]"].append(p2p.max())
        rows["bipolar MUAP duration [ms]"].append(duration(bip[:, r, c], dt))
    print(f"{int(np.count_nonzero(used))} units, {int(used.sum())} firings ({int(isolated.sum())} not overlapped)")
    for name, v in rows.items():
        v = np.asarray(v)
        print(f"{name}: median {np.median(v):.3g}, range {v.min():.3g}-{v.max():.3g}")
    plateau = t >= args.start
    bip = np.diff(phi[:, sel].reshape(len(t), R, C), axis=1)[plateau]
    rms = np.std(bip, axis=0)
    print(f"compound from {args.start:g} ms: bipolar RMS median {np.median(rms):.3g} mV "
          f"(range {rms.min():.3g}-{rms.max():.3g}), needle RMS {np.std(phi[plateau, needle]):.3g} mV")


if __name__ == "__main__":
    main()
