#!/usr/bin/python3
"""compare_runs.py A B [--rtol R --atol A]: the output files of two runs hold the same data.

Every dataset of fibers.h5, volume.h5, emg.h5, probes.h5 and motor_units.h5 in A must exist in B
with the same shape and values: bitwise by default (a restart on the same rank count), within
rtol/atol otherwise (another rank count: solver tolerance). Each XDMF must list exactly the steps
its HDF5 file holds. Exits 1 naming the first difference."""
import argparse, os, re, sys
import h5py, numpy as np

parser = argparse.ArgumentParser()
parser.add_argument("a")
parser.add_argument("b")
parser.add_argument("--rtol", type=float, default=0.0)
parser.add_argument("--atol", type=float, default=0.0)
parser.add_argument("--files", default="fibers.h5,volume.h5,emg.h5,probes.h5,motor_units.h5")
args = parser.parse_args()
failures = []


def datasets(f):
    out = {}
    f.visititems(lambda name, obj: out.__setitem__(name, obj) if isinstance(obj, h5py.Dataset) else None)
    return out


for name in args.files.split(","):
    pa, pb = os.path.join(args.a, name), os.path.join(args.b, name)
    if not os.path.exists(pa) and not os.path.exists(pb):
        continue
    if not (os.path.exists(pa) and os.path.exists(pb)):
        failures.append(f"{name}: only in one run")
        continue
    with h5py.File(pa, "r") as fa, h5py.File(pb, "r") as fb:
        da, db = datasets(fa), datasets(fb)
        if set(da) != set(db):
            failures.append(f"{name}: datasets differ: {sorted(set(da) ^ set(db))[:5]}")
            continue
        for key in sorted(da):
            x, y = da[key][()], db[key][()]
            if x.shape != y.shape:
                failures.append(f"{name}:/{key}: shape {x.shape} vs {y.shape}")
            elif args.rtol == 0 and args.atol == 0:
                if x.dtype.kind in "fiu" and not np.array_equal(x, y):
                    diff = np.max(np.abs(x.astype(float) - y.astype(float)))
                    failures.append(f"{name}:/{key}: not bitwise equal (max |diff| {diff:.3g})")
            elif x.dtype.kind in "fiu" and not np.allclose(x, y, rtol=args.rtol, atol=args.atol):
                diff = np.max(np.abs(x.astype(float) - y.astype(float)))
                failures.append(f"{name}:/{key}: differs beyond rtol {args.rtol}, atol {args.atol} (max {diff:.3g})")
    for run in (args.a, args.b):
        xdmf = os.path.join(run, name.replace(".h5", ".xdmf"))
        if os.path.exists(xdmf):
            listed = len(re.findall(r"<Time Value=", open(xdmf).read()))
            with h5py.File(os.path.join(run, name), "r") as f:
                held = len(f["steps"]) if "steps" in f else 0
                times = f["time"].shape[0] if "time" in f else 0
            if not (listed == held == times):
                failures.append(f"{xdmf}: lists {listed} steps, the HDF5 file holds {held} with {times} times")

for f in failures:
    print("FAIL", f)
if not failures:
    print(f"ok: {args.a} and {args.b} hold the same data" + (" (bitwise)" if args.rtol == 0 == args.atol else ""))
sys.exit(1 if failures else 0)
