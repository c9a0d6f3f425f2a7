"""check_emg.py DIR: emg.h5 of the demo scenario (cuboid 0.3 x 0.3 x 2 cm, 2 mm fat, a needle
at (0.05, 0.05, 1.3) cm, an 8 x 3 grid of 2 mm on y+ centred at z = 1 cm) is consistent:
samples every electrodes.interval (lead fields), the grid datasets slice /phi_e, bipolar = row
differences, positions where the scenario puts them, and at every full solve (volume.h5) each
electrode's lead-field sample equals that phi_e interpolated trilinearly at its position by this script (the cuboid mesh is a tensor
grid, so the interpolation needs no element search).
"""
import json
import os
import sys

import h5py
import numpy as np

run = sys.argv[1]
summary = json.load(open(os.path.join(run, "summary.json")))
sc = summary["scenario"]
dt, end = sc["electrodes"]["interval"], sc["simulation"]["end_time"]
needle = np.array(sc["electrodes"]["needles"][0]["position"])
grid = sc["electrodes"]["grids"][0]
R, C, h = grid["rows"], grid["columns"], grid["spacing"]
top = 0.5 * sc["geometry"]["height"] + sum(l["thickness"] for l in sc["tissue"]["layers"])

with h5py.File(os.path.join(run, "emg.h5"), "r") as f:
    t, phi, pos = f["time"][()], f["phi_e"][()], f["electrodes/position"][()]
    g_phi, g_bip, g_pos = f["grids/0/phi_e"][()], f["grids/0/bipolar"][()], f["grids/0/position"][()]
    kind, row, col = f["electrodes/grid"][()], f["electrodes/row"][()], f["electrodes/column"][()]
    assert f.attrs["needle_names"].decode() == "tip" and f.attrs["grid_faces"].decode() == "y+"

# Samples every electrodes.interval, a multiple of the splitting step.
step = sc["fiber"]["dt_splitting"]
expected_t = np.round(np.arange(0.0, end + 0.5 * dt, dt) / step) * step
expected_t = expected_t[expected_t <= end + step]
assert np.allclose(t, expected_t, rtol=0, atol=1e-9), (t, expected_t)
E = 1 + R * C
assert phi.shape == (len(t), E) and pos.shape == (E, 3)
assert list(kind) == [-1] + [0] * (R * C) and row[0] == -1 and list(row[1:]) == [n // C for n in range(R * C)]
assert np.array_equal(g_phi, phi[:, 1:].reshape(len(t), R, C))
assert np.allclose(g_bip, g_phi[:, 1:, :] - g_phi[:, :-1, :], rtol=0, atol=1e-12)
assert np.allclose(pos[0], needle, atol=1e-12)
rows, cols = np.meshgrid(np.arange(R), np.arange(C), indexing="ij")
expected = np.stack([(cols - (C - 1) / 2) * h + grid["centre"][0], np.full((R, C), top),
                     (rows - (R - 1) / 2) * h + grid["centre"][1]], axis=-1)
assert np.allclose(g_pos, expected, atol=1e-12), (g_pos, expected)
assert np.max(np.abs(phi)) > 1e-3, "no signal"

with h5py.File(os.path.join(run, "volume.h5"), "r") as v:
    xyz = v["mesh/coordinates"][()]
    vt = v["time"][()]
    steps = sorted(v["steps"].keys())
    M = len(np.unique(np.round(xyz[:, 0], 12)))
    N = len(np.unique(np.round(xyz[:, 1], 12)))
    P = len(xyz) // (M * N)
    grid_x, grid_y, grid_z = xyz[:M, 0], xyz[0:M * N:M, 1], xyz[::M * N, 2]

    def interpolate(field, p):
        values = field.reshape(P, N, M)
        idx, w = [], []
        for axis, c in zip((grid_x, grid_y, grid_z), p):
            i = min(max(np.searchsorted(axis, c) - 1, 0), len(axis) - 2)
            idx.append(i)
            w.append((c - axis[i]) / (axis[i + 1] - axis[i]))
        out = 0.0
        for a in range(8):
            bx, by, bz = a & 1, (a >> 1) & 1, (a >> 2) & 1
            weight = (w[0] if bx else 1 - w[0]) * (w[1] if by else 1 - w[1]) * (w[2] if bz else 1 - w[2])
            out += weight * values[idx[2] + bz, idx[1] + by, idx[0] + bx]
        return out

    worst = 0.0
    for s, time in zip(steps, vt):
        n = int(np.argmin(np.abs(t - time)))
        assert abs(t[n] - time) < 1e-9, "volume steps are electrode sample times in this scenario"
        field = v["steps"][s]["phi_e"][()]
        for e in range(E):
            worst = max(worst, abs(interpolate(field, pos[e]) - phi[n, e]))
scale = np.max(np.abs(phi))
assert worst < 1e-6 * scale, f"lead-field samples differ from volume.h5's phi_e by {worst} mV of {scale} mV"
print(f"emg.h5: {len(t)} samples of {E} electrodes, consistent with volume.h5 ({len(steps)} steps) to {worst:.1e} mV")
