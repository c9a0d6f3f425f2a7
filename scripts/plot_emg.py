#!/usr/bin/python3
"""Draws the EMG of a run (emg.h5) to a PNG, into the run's directory by default.

plot_emg.py DIR_OR_EMG_H5 [--output PNG]

Top: one panel per needle set and per grid column (every column; the bipolar row differences
when the grid records them, else the monopolar signals), the traces stacked by row along the
fibers with a scale bar in uV or mV. Middle: the RMS envelope (25 ms moving window) of every
panel's traces, averaged, and the power spectrum (Welch-averaged periodogram of each trace,
averaged) with its median frequency. Bottom, when the run had motor units (motor_units.h5 or
firings.csv beside emg.h5): the firing raster on the same time axis (units without fibers grey:
their firings stimulate nothing) and beside it each unit's discharge rate over time (1 / the
interval to its previous firing). Times in ms, potentials in mV (docs/output.md).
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


def scale_bar(span):
    """A round bar length [mV] near a third of `span`, and its label in uV or mV."""
    target = max(span / 3, 1e-9)
    bar = 10 ** np.floor(np.log10(target))
    for m in (5, 2, 1):
        if m * bar <= target:
            bar *= m
            break
    return bar, (f"{bar * 1e3:g} uV" if bar < 1 else f"{bar:g} mV")


def stacked(ax, t, signals, labels, title):
    """Traces, each minus its mean, offset by 1.2 times the largest peak-to-peak amplitude."""
    span = max(float(np.max(np.ptp(signals, axis=0))) if signals.size else 0.0, 1e-12)
    for n in range(signals.shape[1]):
        ax.plot(t, signals[:, n] - np.mean(signals[:, n]) + 1.2 * span * n, lw=0.7)
    ax.set_yticks([1.2 * span * n for n in range(signals.shape[1])])
    ax.set_yticklabels(labels, fontsize=6)
    bar, label = scale_bar(span)
    x = t[0] + 0.02 * (t[-1] - t[0])
    ax.plot([x, x], [-0.5 * span, -0.5 * span + bar], color="k", lw=2)
    ax.text(x, -0.5 * span + bar / 2, " " + label, fontsize=6, va="center")
    ax.set_title(title, fontsize=8)


def rms_envelope(t, signals, window=25.0):
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    n = max(1, min(len(t), int(round(window / dt))))
    kernel = np.ones(n) / n
    x = signals - signals.mean(axis=0)
    return np.sqrt(np.mean([np.convolve(x[:, k] ** 2, kernel, mode="same") for k in range(x.shape[1])], axis=0))


def spectrum(t, signals):
    """Frequencies [Hz], the mean power spectrum of the traces, and its median frequency [Hz]."""
    dt = float(np.median(np.diff(t))) * 1e-3
    n = min(len(t), 1 << int(np.log2(max(len(t), 2))))
    seg = max(16, n // 4)
    window = np.hanning(seg)
    power = []
    for k in range(signals.shape[1]):
        x = signals[:, k] - np.mean(signals[:, k])
        parts = [x[s:s + seg] for s in range(0, len(x) - seg + 1, seg // 2)] or [np.pad(x, (0, seg - len(x)))]
        power.append(np.mean([np.abs(np.fft.rfft(p * window)) ** 2 for p in parts], axis=0))
    f = np.fft.rfftfreq(seg, dt)
    p = np.mean(power, axis=0)
    cumulative = np.cumsum(p)
    median = float(f[np.searchsorted(cumulative, cumulative[-1] / 2)]) if cumulative[-1] > 0 else 0.0
    return f, p, median


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("source", help="an output directory or its emg.h5")
    parser.add_argument("--output", help="PNG to write (default: emg.png beside emg.h5)")
    args = parser.parse_args()
    path = os.path.join(args.source, "emg.h5") if os.path.isdir(args.source) else args.source
    directory = os.path.dirname(os.path.abspath(path))
    output = args.output or os.path.join(directory, "emg.png")
    panels = []
    with h5py.File(path, "r") as f:
        if "time" not in f:
            sys.exit(f"{path}: no samples")
        t = f["time"][()]
        grid_of = f["electrodes/grid"][()] if "electrodes/grid" in f else np.zeros(0, int)
        needle_names = [n for n in f.attrs.get("needle_names", b"").decode().split(",") if n]
        grid_names = [n for n in f.attrs.get("grid_names", b"").decode().split(",") if n]
        needles = np.flatnonzero(grid_of < 0)
        if needles.size:
            panels.append((f["phi_e"][()][:, needles], needle_names or [str(n) for n in needles], "needles"))
        for g, name in enumerate(grid_names):
            bipolar = f"grids/{g}/bipolar" in f
            data = f[f"grids/{g}/bipolar" if bipolar else f"grids/{g}/phi_e"][()]  # [T, rows, columns]
            for column in range(data.shape[2]):
                labels = [f"r{r+1}-r{r}" if bipolar else f"r{r}" for r in range(data.shape[1])]
                panels.append((data[:, :, column], labels,
                               f"{name} col {column} {'bipolar' if bipolar else 'monopolar'}"))
    if not panels:
        sys.exit(f"{path}: no electrodes")
    has_firings = any(os.path.exists(os.path.join(directory, n)) for n in ("motor_units.h5", "firings.csv"))
    ncols = max(len(panels), 2)
    nrows = 3 if has_firings else 2
    fig = plt.figure(figsize=(max(3.2 * ncols, 9), 4.5 + 2.8 * (nrows - 1)))
    spec = fig.add_gridspec(nrows, ncols, height_ratios=[2.2, 1, 1.3][:nrows])
    for k, (signals, labels, title) in enumerate(panels):
        stacked(fig.add_subplot(spec[0, k]), t, signals, labels, title)
    env = fig.add_subplot(spec[1, : ncols // 2])
    psd = fig.add_subplot(spec[1, ncols // 2:])
    for k, (signals, _, title) in enumerate(panels):
        env.plot(t, rms_envelope(t, signals), lw=0.8, label=title)
        fr, p, median = spectrum(t, signals)
        psd.semilogy(fr, p + 1e-30, lw=0.8, label=f"{title}: median {median:.0f} Hz")
        psd.axvline(median, color=f"C{k % 10}", lw=0.6, ls="--")
    env.set_title("RMS envelope (25 ms window) [mV]", fontsize=8)
    env.set_xlabel("time [ms]")
    psd.set_title("power spectrum, dashed: median frequency", fontsize=8)
    psd.set_xlabel("frequency [Hz]")
    psd.set_xlim(0, min(1000.0, fr[-1]))
    psd.legend(fontsize=5)
    if has_firings:
        firings = load_firings(directory)
        counts = np.ones(len(firings), int)
        mu_h5 = os.path.join(directory, "motor_units.h5")
        if os.path.exists(mu_h5):
            with h5py.File(mu_h5, "r") as f:
                counts = f["motor_units/fiber_count"][()]
        with_fibers = [firings[u] if counts[u] > 0 else [] for u in range(len(firings))]
        without = [firings[u] if counts[u] == 0 else [] for u in range(len(firings))]
        raster = fig.add_subplot(spec[2, : ncols // 2])
        plot_raster(raster, with_fibers, t_range=(float(t[0]), float(t[-1])), linewidth=1.0,
                    label_every=max(1, len(firings) // 6))
        plot_raster(raster, without, t_range=(float(t[0]), float(t[-1])), color="0.7", linewidth=1.0,
                    label_every=max(1, len(firings) // 6))
        fired = sum(1 for u in range(len(firings)) if len(firings[u]) and counts[u] > 0)
        raster.set_title(f"firings: {fired} of {int(np.count_nonzero(counts))} MUs with fibers fired; "
                         f"{len(firings) - int(np.count_nonzero(counts))} without fibers (grey)", fontsize=8)
        rates = fig.add_subplot(spec[2, ncols // 2:])
        for u, times in enumerate(firings):
            times = np.asarray(times)
            if len(times) > 1 and counts[u] > 0:
                rates.plot(times[1:], 1e3 / np.diff(times), lw=0.7, marker=".", ms=2)
        rates.set_title("discharge rate per unit (1 / interval to the previous firing)", fontsize=8)
        rates.set_xlabel("time [ms]")
        rates.set_ylabel("rate [Hz]")
        rates.set_xlim(float(t[0]), float(t[-1]))
    fig.suptitle(f"phi_e at the electrodes: {path}", fontsize=9)
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print(output)


if __name__ == "__main__":
    main()
