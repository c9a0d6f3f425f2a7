#!/usr/bin/python3
"""check_cell_states.py FULL PART: the outputs and checkpoint of test_cell_states.sh.

FULL: an uninterrupted run; PART: the same run stopped at 1.2 ms (checkpoint at 1 ms) and
restarted to the end. Checks fibers.h5's fields (exactly output.states: Vm and m), probes.h5's
series (/probes/0/h and /probes/0/Vm), the checkpoint's datasets (fiber_Vm, fiber_m, fiber_h,
fiber_n) and record (cell_model: name, source_hash, the CellML state names), and that the
restarted run equals the uninterrupted one bit for bit.

check_cell_states.py --edit-record CHECKPOINT VARIANT: rewrites the record of CHECKPOINT:
VARIANT "other" names another model; "old" drops the cell_model entry (a checkpoint written
before cell models) and keeps the states."""
import json
import sys

import h5py
import numpy as np

if sys.argv[1] == "--edit-record":
    path, variant = sys.argv[2], sys.argv[3].rstrip("/").split("/")[-1]
    with h5py.File(path, "r+") as f:
        record = json.loads(f["record"][()].decode())
        if variant == "other":
            record["cell_model"]["name"] = "hodgkin_huxley_1953"
        else:
            del record["cell_model"]
        del f["record"]
        # A NUL-terminated string, as the C writer's (a NULLPAD one read as NULLTERM loses a byte).
        text = json.dumps(record).encode()
        string = h5py.h5t.C_S1.copy()
        string.set_size(len(text) + 1)
        string.set_strpad(h5py.h5t.STR_NULLTERM)
        dataset = h5py.h5d.create(f.id, b"record", string, h5py.h5s.create(h5py.h5s.SCALAR))
        dataset.write(h5py.h5s.ALL, h5py.h5s.ALL, np.array(text, dtype=f"S{len(text) + 1}"))
    sys.exit(0)

full, part = sys.argv[1:3]
with h5py.File(f"{full}/fibers.h5") as f, h5py.File(f"{part}/fibers.h5") as g:
    steps = sorted(f["steps"])
    assert len(steps) == 5, steps
    for s in steps:
        assert sorted(f["steps"][s]) == ["Vm", "m"], sorted(f["steps"][s])
        for name in ("Vm", "m"):
            assert np.array_equal(f["steps"][s][name][()], g["steps"][s][name][()]), f"step {s} {name}"
    assert np.max(f["steps"][steps[-1]]["m"][()]) > 0.5 or np.max(f["steps"][steps[1]]["m"][()]) > 0.5
with h5py.File(f"{full}/probes.h5") as f, h5py.File(f"{part}/probes.h5") as g:
    assert sorted(f["probes/0"]) == ["Vm", "h"], sorted(f["probes/0"])
    for name in ("probes/0/Vm", "probes/0/h", "time"):
        a, b = f[name][()], g[name][()]
        assert a.shape == b.shape and np.array_equal(a, b), name
    h = f["probes/0/h"][()]
    assert 0.0 < h.min() < 0.3 < 0.55 < h.max() < 0.7, (h.min(), h.max())  # inactivation in the AP
with h5py.File(f"{part}/checkpoint.h5") as f:
    names = sorted(k for k in f if k.startswith("fiber_"))
    assert names == ["fiber_Vm", "fiber_h", "fiber_m", "fiber_n"], names
    record = json.loads(f["record"][()].decode())
    model = record["cell_model"]
    assert model["name"] == "hodgkin_huxley_1952", model
    assert model["source_hash"], model
    assert model["states"] == ["membrane/V", "sodium_channel_m_gate/m", "sodium_channel_h_gate/h",
                               "potassium_channel_n_gate/n"], model
print("fields Vm, m; probes h, Vm; checkpoint fiber_Vm/m/h/n with the cell-model record; restart bitwise")
