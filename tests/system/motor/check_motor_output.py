"""Checks motor_units.h5 and firings.csv of runs on different rank counts (argv: scripts dir, runs)."""
import sys

import h5py
import numpy as np

scripts, runs = sys.argv[1], sys.argv[2:]
sys.path.insert(0, scripts)
import plot_raster  # noqa: E402

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def read(run):
    with h5py.File(run + "/motor_units.h5", "r") as f:
        return {name: f[name][()] for name in
                ["/fibers/motor_unit", "/fibers/junction_node", "/fibers/junction_position",
                 "/motor_units/fiber_count", "/motor_units/share", "/motor_units/threshold",
                 "/motor_units/peak_rate", "/motor_units/territory_centre", "/motor_units/territory_radius",
                 "/firings/time", "/firings/offsets", "/firings/motor_unit"]}


reference = read(runs[0])
n, fibers, nodes, length = 30, 13 * 13, 7, 2.0
mu = reference["/fibers/motor_unit"]
check(mu.shape == (fibers,), "one MU entry per fiber")
check(mu.min() >= 0 and mu.max() < n, "every fiber has exactly one MU in 0..n-1")
check(np.array_equal(np.bincount(mu, minlength=n), reference["/motor_units/fiber_count"]), "fiber counts = MU histogram")
check(abs(reference["/motor_units/share"].sum() - 1) < 1e-12, "shares sum to 1")
check(np.all(np.diff(reference["/motor_units/threshold"]) > 0), "thresholds grow with the MU index")
# Junctions: nodes in the central 10 %, positions at z = node * L / (Nz - 1).
node = reference["/fibers/junction_node"]
check(node.min() >= round(0.45 * (nodes - 1)) and node.max() <= round(0.55 * (nodes - 1)), "junctions in the central 10 %")
check(np.allclose(reference["/fibers/junction_position"][:, 2], node * length / (nodes - 1)), "junction z positions")
# Firings: ragged layout consistent; times sorted per MU; smaller MUs recruited first.
offsets, times, owner = reference["/firings/offsets"], reference["/firings/time"], reference["/firings/motor_unit"]
check(offsets[0] == 0 and offsets[-1] == len(times) and np.all(np.diff(offsets) >= 0), "offsets")
firsts = []
for m in range(n):
    t = times[offsets[m]:offsets[m + 1]]
    check(np.all(owner[offsets[m]:offsets[m + 1]] == m), "motor_unit column of MU %d" % m)
    check(np.all(np.diff(t) > 0) and (len(t) == 0 or (t[0] >= 0 and t[-1] < 300)), "sorted times of MU %d" % m)
    if len(t):
        firsts.append(t[0])
check(len(firsts) > 20 and np.all(np.diff(firsts) > 0), "recruitment order by size")
# Identical on every rank count and split.
for run in runs[1:]:
    other = read(run)
    for name, value in reference.items():
        check(np.array_equal(value, other[name]), "%s differs in %s" % (name, run))
    check(open(run + "/firings.csv").read() == open(runs[0] + "/firings.csv").read(), "firings.csv differs in " + run)
# The CSV and the raster script read the same firings.
from_csv = plot_raster.load_firings(runs[0] + "/firings.csv")
from_h5 = plot_raster.load_firings(runs[0])
check(len(from_h5) == n and all(np.array_equal(a, times[offsets[m]:offsets[m + 1]]) for m, a in enumerate(from_h5)), "h5 loader")
check(all(np.allclose(a, b, rtol=0, atol=1e-12) for a, b in zip(from_csv, from_h5)) and len(from_csv) <= n, "CSV = h5")
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
fig, ax = plt.subplots()
collections = plot_raster.plot_raster(ax, from_h5)
check(len(collections) == n, "one raster row per MU")
check(all(np.array_equal(np.sort(c.get_positions()), from_h5[m]) for m, c in enumerate(collections)), "raster ticks at the firings")
fig.savefig(runs[0] + "/raster.png")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("motor ground truth consistent over %d runs (%d firings)" % (len(runs), len(times)))
