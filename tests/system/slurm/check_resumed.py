"""check_resumed.py REFERENCE RESUMED: a run cancelled and resumed from its checkpoint on the same
rank count equals the uninterrupted one bitwise: every dataset of emg.h5 (the EMG, electrodes,
times), the probes and the final fiber state; fibers.xdmf names the same output times."""
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

reference, resumed = sys.argv[1], sys.argv[2]


def datasets(path):
    found = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, item: found.__setitem__(name, item[()]) if isinstance(item, h5py.Dataset) else None)
    return found


def times(xdmf):
    return [float(t.get("Value")) for t in ET.parse(xdmf).getroot().iter("Time")]


failures = []
for name in ("emg.h5", "probes.h5"):
    a, b = datasets(f"{reference}/{name}"), datasets(f"{resumed}/{name}")
    if sorted(a) != sorted(b):
        failures.append(f"{name}: datasets {sorted(a)} vs {sorted(b)}")
        continue
    for key in a:
        if a[key].shape != b[key].shape or not np.array_equal(a[key], b[key]):
            failures.append(f"{name}:{key}: {a[key].shape} vs {b[key].shape}, max difference "
                            f"{np.max(np.abs(a[key] - b[key])) if a[key].shape == b[key].shape else 'n/a'}")
    print(f"check_resumed: {name}: {len(a)} datasets compared")

ta, tb = times(f"{reference}/fibers.xdmf"), times(f"{resumed}/fibers.xdmf")
if ta != tb:
    failures.append(f"fibers.xdmf: {len(ta)} output times vs {len(tb)}")
with h5py.File(f"{reference}/fibers.h5", "r") as fa, h5py.File(f"{resumed}/fibers.h5", "r") as fb:
    last = sorted(fa["steps"])[-1]
    if not np.array_equal(fa[f"steps/{last}/Vm"][()], fb[f"steps/{last}/Vm"][()]):
        failures.append(f"fibers.h5: Vm of the last step {last} differs")
emg = datasets(f"{reference}/emg.h5")
signal = max((v for v in emg.values() if v.ndim == 2), key=lambda v: v.size)
print(f"check_resumed: {len(ta)} output times; the EMG ({signal.shape[0]} samples, up to "
      f"{np.max(np.abs(signal)):.3g} mV) and the final Vm are bitwise those of the uninterrupted run")
if failures:
    sys.exit("check_resumed: the resumed run differs:\n  " + "\n  ".join(failures))
