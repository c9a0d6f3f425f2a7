#!/usr/bin/python3
"""Draws the EMG of a run (emg.h5) to a PNG.

plot_emg.py DIR_OR_EMG_H5 [--output PNG] [--column C]

One panel per needle set and per electrode grid: the grid's monopolar signals of one column
(default: the middle one) stacked by row along the fibers, and its bipolar (row r+1 minus row
r) signals when the file has them. When the run had motor units (motor_units.h5 or
firings.csv beside emg.h5), their firing raster is drawn under the traces on the same time
axis: the ground truth under the signal. Times in ms, potentials in mV (docs/output.md).
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_raster import load_firings, plot_raster  # noqa: E402


def stacked(ax, t, signals, labels, title):
    """Traces, each minus its mean, offset by 1.2 times the largest peak-to-peak amplitude."""
    span = max(float(np.max(np.ptp(signals, axis=0))) if signals.size else 0.0, 1e-12)
    for n in range(signals.shape[1]):
        ax.plot(t, signals[:, n] - np.mean(signals[:, n]) + 1.2 * span * n, lw=1)
    ax.set_yticks([1.2 * span * n for n in range(signals.shape[1])])
    ax.set_yticklabels(labels, fontsize=7)
    ax.set_title(f"{title} (trace spacing {1.2 * span:.3g} mV)", fontsize=9)
    ax.set_xlabel("time [ms]")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("source", help="an output directory or its emg.h5")
    parser.add_argument("--output", help="PNG to write (default: emg.png beside emg.h5)")
    parser.add_argument("--column", type=int, help="grid column to draw (default: the middle one)")
    args = parser.parse_args()
    path = os.path.join(args.source, "emg.h5") if os.path.isdir(args.source) else args.source
    output = args.output or os.path.join(os.path.dirname(path), "emg.png")
    with h5py.File(path, "r") as f:
        if "time" not in f:
            sys.exit(f"{path}: no samples")
        t = f["time"][()]
        grid_of = f["electrodes/grid"][()] if "electrodes/grid" in f else np.zeros(0, int)
        needle_names = [n for n in f.attrs.get("needle_names", b"").decode().split(",") if n]
        grid_names = [n for n in f.attrs.get("grid_names", b"").decode().split(",") if n]
        panels = []
        needles = np.flatnonzero(grid_of < 0)
        if needles.size:
            panels.append((f["phi_e"][()][:, needles], needle_names or [str(n) for n in needles], "needles"))
        for g, name in enumerate(grid_names):
            phi = f[f"grids/{g}/phi_e"][()]  # [T, rows, columns]
            column = args.column if args.column is not None else phi.shape[2] // 2
            rows = phi.shape[1]
            panels.append((phi[:, :, column], [f"r{r}" for r in range(rows)], f"grid {name}, column {column}, monopolar"))
            if f"grids/{g}/bipolar" in f:
                bip = f[f"grids/{g}/bipolar"][()][:, :, column]
                panels.append((bip, [f"r{r+1}-r{r}" for r in range(rows - 1)], f"grid {name}, column {column}, bipolar"))
    if not panels:
        sys.exit(f"{path}: no electrodes")
    directory = os.path.dirname(path) or "."
    has_firings = any(os.path.exists(os.path.join(directory, n)) for n in ("motor_units.h5", "firings.csv"))
    rows = 2 if has_firings else 1
    fig, axes = plt.subplots(rows, len(panels), figsize=(4.5 * len(panels), 5 + 2.5 * (rows - 1)), squeeze=False,
                             sharex="col", gridspec_kw={"height_ratios": [2, 1] if rows == 2 else [1]})
    for ax, (signals, labels, title) in zip(axes[0], panels):
        stacked(ax, t, signals, labels, title)
    if has_firings:
        firings = load_firings(directory)
        fired = sum(1 for f in firings if len(f))
        for ax in axes[0]:
            ax.set_xlabel("")
        for ax in axes[1]:
            plot_raster(ax, firings, t_range=(float(t[0]), float(t[-1])), linewidth=1.2,
                        label_every=max(1, len(firings) // 6))
            ax.set_title(f"motor-unit firings ({fired} of {len(firings)} MUs fired)", fontsize=9)
    fig.suptitle(f"phi_e at the electrodes: {path}", fontsize=9)
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print(output)


if __name__ == "__main__":
    main()
