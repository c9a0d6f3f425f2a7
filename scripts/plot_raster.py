#!/usr/bin/python3
"""Raster of motor-unit firings from a muscle-emg output (motor_units.h5 or firings.csv).

As a module (for scripts/plot_emg.py, which puts the raster under its EMG traces):

    from plot_raster import load_firings, plot_raster
    firings = load_firings("output/demo")          # directory, motor_units.h5 or firings.csv
    plot_raster(ax, firings, t_range=(0, 500))     # one row per MU, MU 0 (smallest) at the bottom

From the command line:

    scripts/plot_raster.py output/demo [-o PNG] [--from 0] [--to 500]   (default output/demo/raster.png)

Times are in ms (the internal unit); MU indices are 0-based, as in the files.
"""
import argparse
import csv
import os
import sys

import numpy as np


def load_firings(path):
    """Firing times [ms] per MU, a list of 1D arrays indexed by the 0-based MU index.

    `path`: an output directory (motor_units.h5 is read, else firings.csv), a motor_units.h5
    file (datasets /firings/time and /firings/offsets, see docs/output.md) or a firings CSV
    (lines mu,time_ms; '#' comments and the header are skipped)."""
    if os.path.isdir(path):
        h5 = os.path.join(path, "motor_units.h5")
        path = h5 if os.path.exists(h5) else os.path.join(path, "firings.csv")
    if path.endswith(".h5"):
        import h5py
        with h5py.File(path, "r") as f:
            times = f["/firings/time"][:]
            offsets = f["/firings/offsets"][:]
        return [times[offsets[m]:offsets[m + 1]] for m in range(len(offsets) - 1)]
    per_mu = {}
    with open(path) as f:
        for row in csv.reader(line for line in f if not line.lstrip().startswith("#")):
            if len(row) < 2:
                continue
            try:
                mu, t = int(row[0]), float(row[1])
            except ValueError:
                continue  # the header
            per_mu.setdefault(mu, []).append(t)
    count = max(per_mu) + 1 if per_mu else 0
    return [np.sort(np.array(per_mu.get(m, []), dtype=float)) for m in range(count)]


def plot_raster(ax, firings, t_range=None, color="k", linewidth=0.8, label_every=None):
    """Draws one short vertical tick per firing, MU m in row m (MU 0, the smallest, lowest).

    Returns the matplotlib EventCollection list of ax.eventplot. `t_range` = (t0, t1) [ms]
    limits the x axis (and the ticks drawn)."""
    rows = []
    for times in firings:
        times = np.asarray(times, dtype=float)
        if t_range is not None:
            times = times[(times >= t_range[0]) & (times <= t_range[1])]
        rows.append(times)
    collections = ax.eventplot(rows, lineoffsets=np.arange(len(rows)), linelengths=0.8,
                               colors=color, linewidths=linewidth) if rows else []
    ax.set_ylim(-0.5, max(len(rows), 1) - 0.5)
    ax.set_ylabel("motor unit")
    ax.set_xlabel("time [ms]")
    if t_range is not None:
        ax.set_xlim(*t_range)
    if label_every:
        ax.set_yticks(range(0, len(rows), label_every))
    return collections


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("path", help="output directory, motor_units.h5 or firings.csv")
    parser.add_argument("-o", "--output", default=None,
                        help="image file to write (default: raster.png in the run's folder)")
    parser.add_argument("--from", dest="t0", type=float, default=None, help="start time [ms]")
    parser.add_argument("--to", dest="t1", type=float, default=None, help="end time [ms]")
    args = parser.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    firings = load_firings(args.path)
    if args.output is None:
        folder = args.path if os.path.isdir(args.path) else os.path.dirname(os.path.abspath(args.path))
        args.output = os.path.join(folder, "raster.png")
    t_range = None
    if args.t0 is not None or args.t1 is not None:
        last = max((t[-1] for t in firings if len(t)), default=1.0)
        t_range = (args.t0 or 0.0, args.t1 if args.t1 is not None else last)
    fig, ax = plt.subplots(figsize=(8, 0.12 * max(len(firings), 10) + 1.5))
    plot_raster(ax, firings, t_range, label_every=max(1, len(firings) // 10))
    ax.set_title("motor-unit firings ({} MUs, {} firings)".format(len(firings), sum(len(t) for t in firings)))
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print("wrote " + args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
