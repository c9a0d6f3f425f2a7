#!/usr/bin/python3
"""Draws the EMG of a run (emg.h5) to a PNG, into the run's directory by default.

plot_emg.py DIR_OR_EMG_H5 [--output PNG]

Top: one panel per needle set and per grid column (every column; the bipolar row differences
when the grid records them, else the monopolar signals), the traces stacked by row along the
fibers with a scale bar in uV or mV. Middle: the RMS envelope over a trailing (causal) 25 ms
window of every panel's traces, averaged, and the power spectral density [mV^2/Hz] (Welch, Hann,
50 % overlap, segments of a quarter of the record and at least 100 ms: the resolution is in the
title) with its median frequency (cumulative power interpolated between bins). Above the panels,
per grid of 4+ rows, the conduction velocity from cross-correlation delays of neighbouring
single-differential channels along the fibers, beside the fibers' own (two probes on one fiber,
else the model's converged value). Bottom, when the run had motor units (motor_units.h5 or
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
    """Causal (trailing) RMS over the last `window` ms, averaged over the traces: the value at t
    uses samples in (t - window, t] only (over the samples so far during the first window), so it
    never rises before the activity does."""
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    n = max(1, min(len(t), int(round(window / dt))))
    x = signals - signals.mean(axis=0)
    c = np.concatenate([np.zeros((1, x.shape[1])), np.cumsum(x ** 2, axis=0)])
    idx = np.arange(1, len(t) + 1)
    lo = np.maximum(idx - n, 0)
    return np.sqrt(np.mean((c[idx] - c[lo]) / (idx - lo)[:, None], axis=1))


def spectrum(t, signals):
    """Welch power spectral density [mV^2/Hz] of the traces (mean-removed, Hann, 50 % overlap),
    averaged over the traces; its median frequency [Hz] (where the cumulative power, linear
    between bins, reaches half); and a description with the resolution. Segments of a quarter of
    the record, at least 100 ms (or the whole record if shorter): about 7 averages and 2.5-10 Hz
    bins for 0.4-1.6 s, one segment of the whole record for a short run (its resolution 1/T)."""
    from scipy.signal import welch
    dt = float(np.median(np.diff(t))) * 1e-3  # [s]
    fs = 1.0 / dt
    total = len(t)
    seg = int(min(total, max(total // 4, round(0.1 * fs))))
    f, p = welch(signals - signals.mean(axis=0), fs=fs, window="hann", nperseg=seg, noverlap=seg // 2,
                 axis=0, scaling="density", detrend=False)
    p = p.mean(axis=1)
    cumulative = np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(f))])
    median = float(np.interp(cumulative[-1] / 2, cumulative, f)) if cumulative[-1] > 0 else 0.0
    segments = 1 + max(0, (total - seg) // (seg - seg // 2))
    what = f"Welch, {segments} Hann segment(s) of {seg * dt * 1e3:.0f} ms, resolution {fs / seg:.1f} Hz"
    return f, p, median, what


def conduction_velocity(t, monopolar, spacing, innervation_row=None):
    """Conduction velocity [m/s] from a grid column's monopolar channels along the fibers
    (rows r at spacing [cm]): the delay of each pair of neighbouring single-differential
    channels on one side of the innervation zone by cross-correlation (the lag of the peak,
    refined by a parabola through its neighbours), CV = spacing / delay, the median over pairs
    on both sides (|delay|). The innervation zone, where the potentials start both ways, is the
    single-differential channel of least RMS (its two electrodes see the same) unless given;
    pairs that include it are skipped. Returns (cv, pairs used)."""
    dt = float(np.median(np.diff(t)))  # [ms]
    x = np.diff(monopolar, axis=1)  # [T, rows - 1] single differential
    x = x - x.mean(axis=0)
    rows = x.shape[1]
    if innervation_row is None:
        innervation_row = int(np.argmin(np.sqrt(np.mean(x ** 2, axis=0))))
    estimates = []
    for a in range(rows - 1):
        b = a + 1
        if a <= innervation_row <= b:
            continue  # a pair across the innervation zone sees propagation both ways
        u, v = x[:, a], x[:, b]
        if np.std(u) == 0 or np.std(v) == 0:
            continue
        c = np.correlate(v, u, mode="full")  # peak at lag = delay of v after u (samples)
        k = int(np.argmax(np.abs(c)))
        shift = 0.0
        if 0 < k < len(c) - 1:
            y0, y1, y2 = np.abs(c[k - 1:k + 2])
            denominator = y0 - 2 * y1 + y2
            shift = 0.5 * (y0 - y2) / denominator if denominator != 0 else 0.0
        lag = (k - (len(u) - 1) + shift) * dt  # [ms]
        if lag != 0:
            estimates.append(spacing * 10.0 / abs(lag))  # cm/ms * 10 = m/s
    return (float(np.median(estimates)) if estimates else float("nan")), len(estimates)


def probe_cv(directory):
    """The fibers' own conduction velocity [m/s] from probes.h5: two probes on one fiber, the
    first times Vm crosses -25 mV (rest + 50 mV, linear between steps), |dz| / dt; None if the
    run has no such pair or the action potential did not reach both."""
    path = os.path.join(directory, "probes.h5")
    if not os.path.exists(path):
        return None
    with h5py.File(path, "r") as f:
        t = f["time"][()]
        nodes, position = f["probes/nodes"][()], f["probes/position"][()]
        vm = [f[f"probes/{p}/Vm"][()] for p in range(len(nodes))]

    def crossing(v):
        k = np.flatnonzero((v[1:] >= -25.0) & (v[:-1] < -25.0))
        if not k.size:
            return None
        k = k[0]
        return t[k] + (t[k + 1] - t[k]) * (-25.0 - v[k]) / (v[k + 1] - v[k])

    for a in range(len(nodes)):
        for b in range(a + 1, len(nodes)):
            if tuple(nodes[a][:2]) != tuple(nodes[b][:2]):
                continue
            ta, tb = crossing(vm[a]), crossing(vm[b])
            if ta is not None and tb is not None and ta != tb:
                return abs(position[b][2] - position[a][2]) / abs(tb - ta) * 10.0
    return None


def true_cv(directory):
    """The fibers' conduction velocity as text: from the probes when two lie on one fiber, else
    the model's converged value (docs/fiber.md)."""
    cv = probe_cv(directory)
    if cv is not None:
        return f"{cv:.3f} m/s (probes.h5)"
    return "1.858 m/s converged for HH at 6.3 degC; 100 um elements 0.1-0.3 % less (docs/fiber.md)"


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
        cv_text = ""
        for g, name in enumerate(grid_names):
            mono = f[f"grids/{g}/phi_e"][()]
            if mono.shape[1] >= 4 and os.path.exists(os.path.join(directory, "summary.json")):
                import json
                grids = json.load(open(os.path.join(directory, "summary.json")))["scenario"]["electrodes"]["grids"]
                spacing = float(grids[g].get("spacing_cm", grids[g].get("spacing", 0.4)))
                cvs = [conduction_velocity(t, mono[:, :, c], spacing) for c in range(mono.shape[2])]
                cv = float(np.nanmedian([c for c, _ in cvs]))
                cv_text += (f"{name}: conduction velocity from the grid {cv:.2f} m/s (cross-correlation delay of "
                            f"neighbouring single-differential channels along the fibers, {sum(n for _, n in cvs)} "
                            f"pairs; biased high where the grid reaches the fiber ends)\nthe fibers' own: "
                            f"{true_cv(directory)}\n")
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
    what = ""
    for k, (signals, _, title) in enumerate(panels):
        env.plot(t, rms_envelope(t, signals), lw=0.8, label=title)
        fr, p, median, what = spectrum(t, signals)
        psd.semilogy(fr, p + 1e-30, lw=0.8, label=f"{title}: median {median:.0f} Hz")
        psd.axvline(median, color=f"C{k % 10}", lw=0.6, ls="--")
    env.set_title("RMS envelope, trailing 25 ms window (causal), mean over each panel's traces", fontsize=8)
    env.set_xlabel("time [ms]")
    env.set_ylabel("RMS [mV]")
    env.legend(fontsize=5)
    psd.set_title(f"power spectral density ({what}); dashed: median frequency", fontsize=7)
    psd.set_xlabel("frequency [Hz]")
    psd.set_ylabel("PSD [mV^2/Hz]")
    psd.set_xlim(0, min(1000.0, fr[-1]))
    psd.legend(fontsize=5)
    if cv_text:
        fig.text(0.5, 0.955, cv_text.strip(), ha="center", va="top", fontsize=7)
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
    fig.tight_layout(rect=(0, 0, 1, 0.94), h_pad=2.5)
    fig.savefig(output, dpi=110)
    print(output)


if __name__ == "__main__":
    main()
