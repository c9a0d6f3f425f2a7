#!/usr/bin/python3
"""What an EMG researcher looks at first, from a run's emg.h5 and its ground truth.

emg_outputs.py DIR [--window BEFORE AFTER] [--no-plots] [--band-pass LOW HIGH] [--snr DB --seed N]

Writes into DIR (docs/output.md describes every field):
  muaps.h5        MUAP templates: each motor unit's potential at every channel, the
                  spike-triggered average over its ground-truth firings (motor_units.h5 or
                  firings.csv) in a window [-BEFORE, AFTER] ms around each firing (default
                  1 and 10 ms); a unit that fired once has its single response. Units without
                  fibers or without a complete window get NaN and count 0.
  muaps/unit_NNN.png  a grid of small plots per unit (the grid's rows x columns, and the needles)
  emg_decomposition.mat   for decomposition tools, in the DEMUSE layout that openhdemg's
                  emg_from_demuse and similar tools import (MATLAB v5): SIG (rows x columns cell of
                  1 x samples channel signals [mV]), fsamp [Hz], IED (the grid spacing [mm]),
                  signal_length, MUPulses (1 x units cell of 1-based sample indices of the
                  ground-truth discharges), IPTs (units x samples, 1 at each discharge: the
                  ground-truth pulse trains), ref_signal (the excitation [%], 0 without motor
                  units), and the layout: grid_rows, grid_columns, grid_spacing_mm,
                  grid_orientation_deg, grid_face, montage, channel_position_cm (channels x 3),
                  needle_names, needle_signals (needles x samples), unit_fiber_count.
  emg_decomposition_otb.mat  the same in the layout of an OTBiolab+ .mat export (openhdemg's
                  emg_from_otb, with ext_factor=0: the discharges are not delayed): Data (samples x
                  signals), Description (signals x 1 cell: the grid's channels column by column,
                  "... MULTIPLE IN 1 (Channel 1->N) - <matrix> (n)[mV]", then "acquired data
                  excitation[%]", then per unit "Decomposition of ... (MUk)[a.u]" (1 at each
                  discharge) and "Source for decomposition of ... (MUk)[a.u]" (the same pulse
                  train)), SamplingFrequency [Hz], Time (samples x 1 [s]).
  emg_decomposition.h5    the same fields as the DEMUSE .mat as plain HDF5 (SIG as [rows, columns,
                  samples], MUPulses as /MUPulses/<unit> 0-based sample indices, IPTs dense).
The first grid of the run is exported (a run with several grids: --grid G).
The exports may be processed as a recording would be: --band-pass LOW HIGH [Hz] (4th-order
Butterworth, zero phase: e.g. 20 450 for surface EMG, 10 5000 for needles), then --snr DB adds
white Gaussian noise of that signal-to-noise ratio per channel (power of the channel over its
record / noise power), seeded (--seed, default 0) so that an export can be reproduced. The raw
signals stay in emg.h5 and the MUAP templates come from them; the exports name the processing
(attribute / field `processing`).
"""
import argparse
import json
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_raster import load_firings  # noqa: E402


def load_run(directory, grid=0):
    """Signals, times and layout of emg.h5, firings and fiber counts of the ground truth."""
    run = {}
    with h5py.File(os.path.join(directory, "emg.h5"), "r") as f:
        run["time"] = f["time"][()]
        run["phi"] = f["phi_e"][()]  # [T, E]
        run["grid_of"] = f["electrodes/grid"][()]
        run["row"], run["column"] = f["electrodes/row"][()], f["electrodes/column"][()]
        run["position"] = f["electrodes/position"][()]
        run["needle_names"] = [n for n in f.attrs.get("needle_names", b"").decode().split(",") if n]
        run["grid_names"] = [n for n in f.attrs.get("grid_names", b"").decode().split(",") if n]
        run["grid_faces"] = [n for n in f.attrs.get("grid_faces", b"").decode().split(",") if n]
        run["per_unit"] = f["per_unit/phi_e"][()] if "per_unit/phi_e" in f else None  # [T, U + 1, E]
    summary = json.load(open(os.path.join(directory, "summary.json")))
    grids = summary["scenario"].get("electrodes", {}).get("grids", [])
    run["grid"] = grids[grid] if grid < len(grids) else None
    run["grid_index"] = grid
    run["interval"] = float(np.median(np.diff(run["time"]))) if len(run["time"]) > 1 else 1.0
    run["firings"] = load_firings(directory)
    motor_units = summary["scenario"].get("motor_units", {})
    run["excitation"] = motor_units.get("excitation", []) if motor_units.get("enabled", False) else []
    counts = None
    mu_h5 = os.path.join(directory, "motor_units.h5")
    if os.path.exists(mu_h5):
        with h5py.File(mu_h5, "r") as f:
            counts = f["motor_units/fiber_count"][()]
    run["fiber_count"] = counts if counts is not None else np.ones(len(run["firings"]), int)
    return run


def firing_samples(run, unit):
    """Sample indices (0-based, nearest sample) of a unit's firings within the record."""
    t0, dt, T = run["time"][0], run["interval"], len(run["time"])
    idx = np.rint((np.asarray(run["firings"][unit]) - t0) / dt).astype(int)
    return idx[(idx >= 0) & (idx < T)]


def muap_templates(run, before, after):
    """Spike-triggered averages of the compound signal [units, window, E] (what a decomposition
    sees), the firings used per unit, how many of those no other unit's firing overlapped (no
    firing of another unit with fibers within the window), window offsets [ms], and with
    per-unit signals the mean of each unit's own signal over the same windows (its true mean
    MUAP; else None)."""
    dt = run["interval"]
    lo, hi = int(round(before / dt)), int(round(after / dt))
    phi, T = run["phi"], len(run["time"])
    units = len(run["firings"])
    templates = np.full((units, lo + hi + 1, phi.shape[1]), np.nan)
    true = None if run["per_unit"] is None else np.full_like(templates, np.nan)
    used, isolated = np.zeros(units, int), np.zeros(units, int)
    samples = [firing_samples(run, u) if run["fiber_count"][u] > 0 else np.zeros(0, int) for u in range(units)]
    for u in range(units):
        if run["fiber_count"][u] == 0:
            continue
        starts = [s for s in samples[u] if s - lo >= 0 and s + hi < T]
        if starts:
            templates[u] = np.mean([phi[s - lo:s + hi + 1] for s in starts], axis=0)
            if true is not None:
                true[u] = np.mean([run["per_unit"][s - lo:s + hi + 1, u] for s in starts], axis=0)
            used[u] = len(starts)
            others = np.sort(np.concatenate([samples[v] for v in range(units) if v != u] + [np.zeros(0, int)]))
            for s in starts:
                # Another MUAP [f - lo, f + hi] overlaps this window [s - lo, s + hi] when
                # s - lo - hi <= f <= s + hi + lo.
                a = np.searchsorted(others, s - lo - hi, side="left")
                b = np.searchsorted(others, s + hi + lo, side="right")
                isolated[u] += a == b
    return templates, used, isolated, np.arange(-lo, hi + 1) * dt, true


def write_muaps(directory, run, templates, used, isolated, offsets, true):
    with h5py.File(os.path.join(directory, "muaps.h5"), "w") as f:
        f["templates"] = templates
        f["templates"].attrs["units"] = "mV"
        f["templates"].attrs["layout"] = "[unit, sample of the window, electrode as in emg.h5]"
        f["templates"].attrs["what"] = ("spike-triggered average of the compound signal over the unit's "
                                        "ground-truth firings: what a decomposition would see (other units' "
                                        "potentials included where they overlap; see firings_isolated)")
        f["window_time"] = offsets
        f["window_time"].attrs["units"] = "ms after the firing"
        f["firings_used"] = used
        f["firings_isolated"] = isolated
        f["firings_isolated"].attrs["what"] = ("firings of firings_used whose window no other unit's firing "
                                               "(of a unit with fibers) overlaps: no other MUAP starts within "
                                               "the window nor ends in it")
        f["fiber_count"] = np.asarray(run["fiber_count"])
        f.attrs["method"] = "spike-triggered average over the ground-truth firings (single response if one)"
        if true is not None:
            f["mean_muaps"] = true
            f["mean_muaps"].attrs["units"] = "mV"
            f["mean_muaps"].attrs["what"] = ("the mean of each unit's own signal (emg.h5 /per_unit/phi_e) over the "
                                             "same windows: its true mean MUAP, no other unit in it")
            f["muap_trains"] = h5py.ExternalLink("emg.h5", "/per_unit/phi_e")
            f.attrs["muap_trains"] = ("each unit's true MUAP train [T, unit (U + 1: fibers without one), "
                                      "electrode], a link to emg.h5 /per_unit/phi_e")


# OTB matrices by (rows, columns, spacing [mm]) with as many channels as the grid (openhdemg's
# emg_from_otb takes the channel count and the IED from the code in Description): a grid of
# another shape gets a code of its own, which emg_from_otb does not know (docs/output.md).
OTB_MATRICES = {(8, 8, 10.0): "GR10MM0808", (8, 4, 10.0): "GR10MM0804"}


def excitation_percent(run):
    """The excitation profile [%] at the sample times (linear between the points, right-continuous
    at steps, constant outside); zeros without motor units."""
    points = run["excitation"]
    t = run["time"]
    if not points:
        return np.zeros(len(t))
    times = np.array([p["time"] for p in points])
    levels = 100.0 * np.array([p["level"] for p in points])
    k = np.searchsorted(times, t, side="right") - 1
    inner = (k >= 0) & (k < len(times) - 1)
    out = np.where(k < 0, levels[0], levels[np.clip(k, 0, len(times) - 1)])
    ki = k[inner]
    out[inner] = levels[ki] + (levels[ki + 1] - levels[ki]) * (t[inner] - times[ki]) / (times[ki + 1] - times[ki])
    return out


def otb_description(run, R, C, spacing_mm):
    """Column names of an OTB+ export for the grid's R x C channels (column by column) and the units."""
    grid = run["grid"] or {}
    matrix = OTB_MATRICES.get((R, C, round(spacing_mm, 6)), f"GRID{R:02d}x{C:02d}-{spacing_mm:g}MM")
    source = f"muscle-emg grid {grid.get('name', '')} - MULTIPLE IN 1 (Channel 1->{R * C}) - {matrix}"
    names = [f"{source} ({n + 1})[mV]" for n in range(R * C)]
    names.append("acquired data excitation[%]")
    units = len(run["firings"])
    names += [f"Decomposition of {source} (MU{u})[a.u]" for u in range(units)]
    names += [f"Source for decomposition of {source} (MU{u})[a.u]" for u in range(units)]
    return names, matrix


def export(directory, run):
    """The DEMUSE-layout .mat, the OTB+-layout .mat and the HDF5 twin; returns the DEMUSE fields."""
    g = run["grid_index"]
    T = len(run["time"])
    fsamp = 1e3 / run["interval"]
    sel = np.flatnonzero(run["grid_of"] == g)
    grid = run["grid"] or {}
    R = int(grid.get("rows", 0)) if sel.size else 0
    C = int(grid.get("columns", 0)) if sel.size else 0
    spacing_mm = 10.0 * float(grid.get("spacing", 0.0))
    sig = np.zeros((R, C, T))
    for e in sel:
        sig[run["row"][e], run["column"][e]] = run["phi"][:, e]
    pulses = [firing_samples(run, u) for u in range(len(run["firings"]))]
    ipts = np.zeros((len(pulses), T))
    for u, p in enumerate(pulses):
        ipts[u, p] = 1.0
    excitation = excitation_percent(run)
    needles = np.flatnonzero(run["grid_of"] < 0)
    fields = dict(fsamp=fsamp, IED=spacing_mm, signal_length=T, ref_signal=excitation, IPTs=ipts,
                  grid_rows=R, grid_columns=C, grid_spacing_mm=spacing_mm,
                  grid_orientation_deg=float(grid.get("orientation", 0.0)), grid_face=grid.get("face", ""),
                  montage=grid.get("montage", "monopolar"), channel_position_cm=run["position"][sel],
                  needle_names=",".join(run["needle_names"]), needle_signals=run["phi"][:, needles].T,
                  unit_fiber_count=np.asarray(run["fiber_count"], float), time_ms=run["time"])
    import scipy.io
    mat = dict(fields)
    sig_cell = np.empty((R, C), dtype=object)
    for r in range(R):
        for c in range(C):
            sig_cell[r, c] = sig[r, c][np.newaxis, :]
    mat["SIG"] = sig_cell
    pulse_cell = np.empty((1, len(pulses)), dtype=object)
    for u, p in enumerate(pulses):
        pulse_cell[0, u] = (p + 1).astype(float)[np.newaxis, :]  # MATLAB: 1-based
    mat["MUPulses"] = pulse_cell
    mat["processing"] = run.get("processing", "none (raw)")
    scipy.io.savemat(os.path.join(directory, "emg_decomposition.mat"), mat, format="5")

    names, _ = otb_description(run, R, C, spacing_mm)
    channels = sig.transpose(1, 0, 2).reshape(R * C, T)  # column by column: channel r + R c
    data = np.concatenate([channels, excitation[np.newaxis, :], ipts, ipts]).T
    description = np.empty((len(names), 1), dtype=object)
    description[:, 0] = names
    scipy.io.savemat(os.path.join(directory, "emg_decomposition_otb.mat"),
                     {"Data": data, "Description": description, "SamplingFrequency": fsamp,
                      "Time": (1e-3 * run["time"])[:, np.newaxis]}, format="5")

    with h5py.File(os.path.join(directory, "emg_decomposition.h5"), "w") as f:
        for k, v in fields.items():
            f[k] = v
        f["SIG"] = sig
        for u, p in enumerate(pulses):
            f[f"MUPulses/{u}"] = p
        f.attrs["MUPulses"] = "0-based sample indices here; 1-based in the .mat"
        f.attrs["processing"] = run.get("processing", "none (raw)")
    return fields


def plot_muaps(directory, run, templates, used, isolated, offsets, true):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = os.path.join(directory, "muaps")
    os.makedirs(out, exist_ok=True)
    g = run["grid_index"]
    sel = np.flatnonzero(run["grid_of"] == g)
    needles = np.flatnonzero(run["grid_of"] < 0)
    R = int(run["row"][sel].max()) + 1 if sel.size else 0
    C = int(run["column"][sel].max()) + 1 if sel.size else 0
    written = []
    for u in np.flatnonzero(used):
        cols = max(C, 1) + (1 if needles.size else 0)
        fig, axes = plt.subplots(max(R, 1), cols, figsize=(max(1.3 * cols + 0.5, 4.0), 0.9 * max(R, 1) + 1.6),
                                 sharex=True, sharey=True, squeeze=False)
        for ax in axes.flat:
            ax.axis("off")
        for e in sel:
            ax = axes[run["row"][e], run["column"][e]]
            if true is not None:
                ax.plot(offsets, true[u, :, e], lw=0.8, color="k")
            ax.plot(offsets, templates[u, :, e], lw=0.6, ls="--" if true is not None else "-", color="C0")
        for n, e in enumerate(needles[:max(R, 1)]):
            ax = axes[n, cols - 1]
            if true is not None:
                ax.plot(offsets, true[u, :, e], lw=0.8, color="k")
            ax.plot(offsets, templates[u, :, e], lw=0.6, ls="--" if true is not None else "-", color="C3")
            ax.set_title(f"needle {run['needle_names'][n] if n < len(run['needle_names']) else n}", fontsize=6)
        span = np.nanmax(np.abs(templates[u]))
        what = ("black: true mean MUAP (per-unit signal)\ndashed: spike-triggered average of the EMG"
                if true is not None else "spike-triggered average of the EMG\n(what a decomposition sees)")
        fig.suptitle(f"MU {u}: {used[u]} firing(s), {isolated[u]} not overlapped\nby another unit, "
                     f"{run['fiber_count'][u]} fibers\n{what}\n"
                     f"rows along the fibers, y +-{span:.3g} mV,\nx {offsets[0]:.3g}..{offsets[-1]:.3g} ms",
                     fontsize=7)
        path = os.path.join(out, f"unit_{u:03d}.png")
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(path)
    return written


def process(run, band_pass=None, snr_db=None, seed=0):
    """The signals [T, E] as exported: band-passed, then with seeded white noise at snr_db."""
    x = np.array(run["phi"], dtype=float)
    steps = []
    if band_pass:
        from scipy.signal import butter, sosfiltfilt
        fs = 1e3 / run["interval"]
        low, high = band_pass
        high = min(high, 0.45 * fs)
        sos = butter(4, [low, high], btype="bandpass", fs=fs, output="sos")
        x = sosfiltfilt(sos, x, axis=0)
        steps.append(f"band-pass {low:g}-{high:g} Hz (4th-order Butterworth, zero phase)")
    if snr_db is not None:
        rng = np.random.default_rng(seed)
        power = np.mean((x - x.mean(axis=0)) ** 2, axis=0)
        x = x + rng.standard_normal(x.shape) * np.sqrt(power / 10 ** (snr_db / 10))
        steps.append(f"white Gaussian noise at {snr_db:g} dB SNR per channel (seed {seed})")
    return x, "; ".join(steps) or "none (raw)"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", help="a run's output directory (emg.h5, summary.json, motor_units.h5)")
    parser.add_argument("--window", nargs=2, type=float, default=(1.0, 10.0), metavar=("BEFORE", "AFTER"),
                        help="MUAP window around each firing [ms]")
    parser.add_argument("--grid", type=int, default=0, help="grid to export (default the first)")
    parser.add_argument("--no-plots", action="store_true", help="only muaps.h5 and the exports")
    parser.add_argument("--band-pass", nargs=2, type=float, metavar=("LOW", "HIGH"),
                        help="band-pass the exports [Hz] (raw kept in emg.h5)")
    parser.add_argument("--snr", type=float, help="add white noise of this SNR [dB] to the exports")
    parser.add_argument("--seed", type=int, default=0, help="seed of the noise")
    args = parser.parse_args(argv)
    run = load_run(args.directory, args.grid)
    templates, used, isolated, offsets, true = muap_templates(run, *args.window)
    write_muaps(args.directory, run, templates, used, isolated, offsets, true)
    processed, processing = process(run, args.band_pass, args.snr, args.seed)
    export(args.directory, dict(run, phi=processed, processing=processing))
    plots = [] if args.no_plots else plot_muaps(args.directory, run, templates, used, isolated, offsets, true)
    print(f"muaps.h5: {int(np.count_nonzero(used))} of {len(used)} units with templates "
          f"({'true mean MUAPs from the per-unit signals beside the' if true is not None else 'the'} "
          f"spike-triggered averages, {int(isolated.sum())} of {int(used.sum())} firings not overlapped); "
          f"emg_decomposition.mat (DEMUSE), emg_decomposition_otb.mat (OTB+), emg_decomposition.h5; "
          f"{len(plots)} MUAP plots in {os.path.join(args.directory, 'muaps')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
