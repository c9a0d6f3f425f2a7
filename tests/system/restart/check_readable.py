#!/usr/bin/python3
"""check_readable.py DIR: after a kill at any moment, every output file of DIR opens, each XDMF
lists only steps whose data are in its HDF5 file, and meshio reads the volume series."""
import os, re, sys
import h5py

d = sys.argv[1]
problems = []
for name in ("fibers.h5", "volume.h5", "emg.h5", "probes.h5", "motor_units.h5", "checkpoint.h5"):
    path = os.path.join(d, name)
    if not os.path.exists(path):
        continue
    try:
        with h5py.File(path, "r") as f:
            f.visititems(lambda n, o: o[()] if isinstance(o, h5py.Dataset) else None)
            if name in ("fibers.h5", "volume.h5"):
                xdmf = os.path.join(d, name.replace(".h5", ".xdmf"))
                if os.path.exists(xdmf):
                    text = open(xdmf).read()
                    if not text.rstrip().endswith("</Xdmf>"):
                        problems.append(f"{xdmf}: not a complete XML file")
                    for path_in_h5 in re.findall(r"\.h5:(/[^<]+)<", text):
                        if path_in_h5 not in f:
                            problems.append(f"{xdmf} names {path_in_h5}, which {name} does not hold")
                            break
    except Exception as e:  # noqa: BLE001 - any failure to read is the finding
        problems.append(f"{path}: cannot be read: {e}")
volume = os.path.join(d, "volume.xdmf")
if os.path.exists(volume) and not problems:
    import meshio
    try:
        with meshio.xdmf.TimeSeriesReader(volume) as reader:
            reader.read_points_cells()
            for k in range(reader.num_steps):
                reader.read_data(k)
    except BaseException as e:  # meshio calls sys.exit on a failed read
        problems.append(f"{volume}: meshio cannot read it: {e!r}")
for p in problems:
    print("FAIL", p)
print("ok: every file readable" if not problems else "")
sys.exit(1 if problems else 0)
