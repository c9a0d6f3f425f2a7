"""Firing-time CSVs for the EMG system tests: one unit's own train among background units."""
import os


def background_firings(rng, units, end, first, gaps):
    """(mu, t) of units 0..units-1, each from a uniform start in [0, first) with uniform gaps [ms]."""
    firings = []
    for mu in range(units):
        t = rng.uniform(0.0, first)
        while t < end:
            firings.append((mu, t))
            t += rng.uniform(*gaps)
    return firings


def write_firing_csvs(work, sets):
    """Writes WORK/NAME.csv (mu,time; sorted by time) for each (name, firings) of `sets`."""
    for name, rows in sets:
        with open(os.path.join(work, f"{name}.csv"), "w") as f:
            f.write("mu,time\n" + "".join(f"{mu},{t:.6f}\n" for mu, t in sorted(rows, key=lambda r: r[1])))
