#!/usr/bin/python3
"""The benchmark's fiber in NEURON: a cylinder of radius a = 2/Am (Am = 500 1/cm: a = 40 um),
axial resistivity 1/sigma_eff (3.828 mS/cm: 261.2 Ohm cm), Cm 1 uF/cm^2, NEURON's hh mechanism
at 6.3 degC (its rest convention is -65 mV, ours -75 mV: both compared as deviations from rest),
Crank-Nicolson (secondorder = 2), one thread.

  neuron_fiber.py perf DT MS         10 sections x 1481 segments (14.8 cm), wall s per simulated ms
  neuron_fiber.py cv DX DT           one 4 cm section, segments of DX cm, stimulated at its left end:
                                     CV [m/s] between 1.5 and 3 cm (Vm 50 mV above rest, upward)
"""
import sys
import time

from neuron import h

AM, SIGMA = 500.0, 3.828  # [1/cm], [mS/cm]
DIAM_UM = 2 * (2.0 / AM) * 1e4  # [um]
RA = 1000.0 / SIGMA  # [Ohm cm]


def fiber(length_cm, nseg):
    sec = h.Section()
    sec.L = length_cm * 1e4
    sec.diam = DIAM_UM
    sec.nseg = nseg
    sec.Ra = RA
    sec.cm = 1.0
    sec.insert("hh")
    return sec


def setup(dt):
    h.load_file("stdrun.hoc")
    h.celsius = 6.3
    h.secondorder = 2
    h.dt = dt
    h.steps_per_ms = 1.0 / dt


def stimulate(sec, x, length_cm):
    # 200 uA/cm^2 on 0.1 cm of membrane for 0.25 ms, as our benchmark stimulus.
    area = 3.141592653589793 * (DIAM_UM * 1e-4) * 0.1  # [cm^2]
    stim = h.IClamp(sec(x))
    stim.delay, stim.dur, stim.amp = 0.0, 0.25, 200e-6 * area * 1e9  # [nA]
    return stim


def perf(dt, ms):
    setup(dt)
    secs = [fiber(14.8, 1481) for _ in range(10)]
    stims = [stimulate(s, 0.5, 14.8) for s in secs]
    h.finitialize(-65.0)
    start = time.perf_counter()
    h.continuerun(ms)
    wall = time.perf_counter() - start
    print("wall_per_ms %.6f" % (wall / ms))


def cv(dx, dt):
    setup(dt)
    length = 4.0
    nseg = int(round(length / dx))
    sec = fiber(length, nseg)
    stim = stimulate(sec, 0.5 / nseg, length)
    t = h.Vector().record(h._ref_t)
    x1, x2 = 1.5 / length, 3.0 / length
    v1 = h.Vector().record(sec(x1)._ref_v)
    v2 = h.Vector().record(sec(x2)._ref_v)
    h.finitialize(-65.0)
    h.continuerun(22.0)
    threshold = -65.0 + 50.0

    def crossing(v):
        for k in range(1, len(v)):
            if v[k] >= threshold > v[k - 1]:
                return t[k - 1] + (t[k] - t[k - 1]) * (threshold - v[k - 1]) / (v[k] - v[k - 1])
        return float("nan")

    # Segment centres: the recorded positions are the centres nearest x1, x2.
    c1 = (int(x1 * nseg) + 0.5) / nseg * length
    c2 = (int(x2 * nseg) + 0.5) / nseg * length
    print("cv %.6f" % ((c2 - c1) / (crossing(v2) - crossing(v1)) * 10.0))


if __name__ == "__main__":
    mode = sys.argv[1]
    if mode == "perf":
        perf(float(sys.argv[2]), float(sys.argv[3]))
    else:
        cv(float(sys.argv[2]), float(sys.argv[3]))
