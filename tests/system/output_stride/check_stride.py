"""Checks the runs of test_output_stride.sh (argument: its work directory).

For each of 1 rank, 2 ranks split across x and 2 ranks split along z, the run with
output.fiber_stride 3 and output.node_stride 4 against the run without strides:
- fibers.h5 of the strided run holds exactly (bitwise) the values the full run wrote at fibers
  (0, 3, 6) x (0, 3, 6, 9) and nodes 0, 4, ..., 48: coordinates, Vm, m, h, n at every step;
- its topology joins consecutive kept nodes of each kept fiber, and its `stride` attribute says so;
- meshio reads fibers.xdmf: the same points, 2-node lines, and the steps' Vm;
- probes.h5 is the same as without strides.
The 2-rank run resumed from its checkpoint with the same strides equals the run it continues.
"""
import os
import sys

import h5py
import meshio
import numpy as np

work = sys.argv[1]
FX, FY, NZ = 7, 10, 49
K, KZ = 3, 4
fx, fy, nz = (FX - 1) // K + 1, (FY - 1) // K + 1, (NZ - 1) // KZ + 1


def read(path):
    with h5py.File(path, "r") as f:
        steps = sorted(f["steps"])
        return {
            "stride": f.attrs.get("stride", b"").decode(),
            "coordinates": f["mesh/coordinates"][()],
            "topology": f["mesh/topology"][()],
            "time": f["time"][()],
            "fields": {s: {n: f["steps"][s][n][()] for n in f["steps"][s]} for s in steps},
        }


def kept(values):
    """The kept nodes of a field of the whole grid (natural order, x fastest)."""
    grid = values.reshape((NZ, FY, FX) + values.shape[1:])
    return grid[::KZ, ::K, ::K].reshape((-1,) + values.shape[1:])


def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
    return out


# The expected topology of the kept grid: segment (a, b, c) joins node (a, b, c) to (a, b, c + 1).
a, b, c = np.meshgrid(np.arange(fx), np.arange(fy), np.arange(nz - 1), indexing="ij")
first = (a + fx * (b + fy * c)).transpose(2, 1, 0).reshape(-1)
segments = np.stack([first, first + fx * fy], axis=1)

for split in ("np1", "np2x", "np2z"):
    full = read(os.path.join(work, f"all_{split}", "fibers.h5"))
    part = read(os.path.join(work, f"kept_{split}", "fibers.h5"))
    assert part["stride"] == "3 3 4", f"{split}: stride attribute {part['stride']}"
    assert full["stride"] == "1 1 1", f"{split}: stride attribute {full['stride']}"
    assert part["coordinates"].shape == (fx * fy * nz, 3)
    assert np.array_equal(part["coordinates"], kept(full["coordinates"])), f"{split}: coordinates"
    assert np.array_equal(part["topology"], segments), f"{split}: topology"
    assert np.array_equal(part["time"], full["time"]) and len(part["time"]) >= 9, f"{split}: times {full['time']}"
    assert part["fields"].keys() == full["fields"].keys()
    for step, fields in full["fields"].items():
        assert sorted(fields) == ["Vm", "h", "m", "n"], sorted(fields)
        for name, values in fields.items():
            assert np.array_equal(part["fields"][step][name], kept(values)), f"{split}: step {step} {name}"
    peak = max(np.max(f["Vm"]) for f in part["fields"].values())
    assert peak > 0.0, f"{split}: no action potential in the kept nodes ({peak} mV)"
    p_full = datasets(os.path.join(work, f"all_{split}", "probes.h5"))
    p_part = datasets(os.path.join(work, f"kept_{split}", "probes.h5"))
    assert p_full.keys() == p_part.keys() and all(np.array_equal(p_full[k], p_part[k]) for k in p_full), \
        f"{split}: probes.h5 differs"

    # meshio, an independent reader of the XDMF.
    with meshio.xdmf.TimeSeriesReader(os.path.join(work, f"kept_{split}", "fibers.xdmf")) as reader:
        points, cells = reader.read_points_cells()
        assert np.array_equal(points, part["coordinates"]), f"{split}: meshio points"
        assert len(cells) == 1 and cells[0].type == "line", cells
        assert np.array_equal(cells[0].data, segments), f"{split}: meshio lines"
        assert reader.num_steps == len(part["time"]), (reader.num_steps, len(part["time"]))
        for s in range(reader.num_steps):
            t, point_data, _ = reader.read_data(s)
            assert abs(t - part["time"][s]) < 1e-12
            assert np.array_equal(point_data["Vm"], part["fields"][f"{s:06d}"]["Vm"]), f"{split}: meshio Vm {s}"
    print(f"{split}: fibers.h5 with strides 3, 3, 4 = the full run at the kept nodes "
          f"({fx * fy * nz} of {FX * FY * NZ}, {len(part['time'])} steps, Vm m h n bitwise; peak {peak:.1f} mV); "
          f"meshio reads it; probes unchanged")

# The 2-rank run across ranks agrees with the 1-rank run to solver tolerance.
one, two = read(os.path.join(work, "kept_np1", "fibers.h5")), read(os.path.join(work, "kept_np2z", "fibers.h5"))
err = max(np.max(np.abs(one["fields"][s]["Vm"] - two["fields"][s]["Vm"])) for s in one["fields"])
assert err < 1e-6, f"1 and 2 ranks differ by {err} mV"

# The restart with the same strides: equal to the run before it was continued.
before = datasets(os.path.join(work, "kept_np2z", "fibers.h5"))
after = datasets(os.path.join(work, "kept_np2z_extended", "fibers.h5"))
# Extended beyond the run's end: its output steps are the run's up to the last output time
# before the old end (the old end's own step, 1.002 ms, is no output time of the longer run).
tb, ta = before["time"], after["time"]
same = next((i for i in range(min(len(tb), len(ta))) if tb[i] != ta[i]), min(len(tb), len(ta)))
assert same >= len(tb) - 1 and len(ta) > len(tb), (tb, ta)
for k in before:
    if k == "time" or (k.startswith("steps/") and int(k.split("/")[1]) >= same):
        continue
    assert k in after and np.array_equal(before[k], after[k]), f"the restart with strides differs in {k}"
print(f"1 and 2 ranks agree to {err:.1e} mV; the restart from 0.8 ms with the same strides is bitwise the run")
print("output stride checks passed")
