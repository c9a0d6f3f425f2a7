#!/usr/bin/python3
"""check_single_cell.py HEUN.csv CVODE.csv: the Heun trace of --single-cell against CVODE's.

Both files: a header (t, then the states by CellML name) and one row per sample, at the same
times. Checks (the issue's bounds for a model at its documented Heun step): |Vm_heun - Vm_cvode|
<= 0.5 mV at every sample, the peaks within 0.2 mV, their times within 0.01 ms, an action
potential (peak above rest + 50 mV), and the other states within 0.01 (gates, dimensionless)."""
import sys

import numpy as np

heun, cvode = (np.loadtxt(p, delimiter=",", skiprows=1) for p in sys.argv[1:3])
assert heun.shape == cvode.shape, (heun.shape, cvode.shape)
assert np.allclose(heun[:, 0], cvode[:, 0], atol=1e-9), "sample times differ"
vm_h, vm_c = heun[:, 1], cvode[:, 1]
error = np.max(np.abs(vm_h - vm_c))
peak_h, peak_c = np.max(vm_h), np.max(vm_c)
time_h, time_c = heun[np.argmax(vm_h), 0], cvode[np.argmax(vm_c), 0]
gates = np.max(np.abs(heun[:, 2:] - cvode[:, 2:]))
print(f"samples {len(vm_h)} every {heun[1, 0] - heun[0, 0]:.4g} ms: max |Vm_heun - Vm_cvode| {error:.3g} mV, "
      f"peak {peak_h:.4f} vs {peak_c:.4f} mV at {time_h:.4f} vs {time_c:.4f} ms, gates {gates:.3g}")
assert peak_c > vm_c[0] + 50, "no action potential"
assert error <= 0.5, error
assert abs(peak_h - peak_c) <= 0.2
assert abs(time_h - time_c) <= 0.01 + 1e-9
assert gates <= 0.01
