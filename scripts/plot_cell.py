#!/usr/bin/python3
"""Plot of a single-cell run (muscle-emg SCENARIO --single-cell --output DIR): DIR/cell.csv, the
time in ms and every state of the cell model by its CellML name.

    scripts/plot_cell.py DIR [-o cell.png]

Top: Vm (the first state whose name ends in /V or /Vm, else the first state) [mV]. Bottom:
every other state scaled to its own range over the run (0 at its minimum, 1 at its maximum), at
most 12 labelled. Writes DIR/cell.png unless -o says otherwise. Needs numpy and matplotlib
(Debian's /usr/bin/python3 has them); without them it says so and exits 0.
"""
import argparse
import csv
import os
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("-o", "--output")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError as e:
        print(f"plot_cell.py: no plot ({e})")
        return 0
    path = os.path.join(args.directory, "cell.csv")
    with open(path) as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    t, names = data[:, 0], header[1:]
    vm = next((i for i, n in enumerate(names) if n.endswith("/V") or n.endswith("/Vm")), 0)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    top.plot(t, data[:, 1 + vm], color="k")
    top.set_ylabel(f"{names[vm]} [mV]")
    others = [i for i in range(len(names)) if i != vm]
    for n, i in enumerate(others):
        y = data[:, 1 + i]
        span = np.ptp(y)
        bottom.plot(t, (y - y.min()) / span if span > 0 else 0 * y, label=names[i] if n < 12 else None)
    bottom.set_ylabel("other states (scaled to their range)")
    bottom.set_xlabel("t [ms]")
    if others:
        bottom.legend(fontsize="x-small", ncol=2)
    fig.tight_layout()
    out = args.output or os.path.join(args.directory, "cell.png")
    fig.savefig(out, dpi=100)
    print(f"plot_cell.py: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
