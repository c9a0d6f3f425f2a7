#!/usr/bin/python3
"""Fiber benchmark driver: ours (build/bin/bench_fiber) against a scalar build of the same kernels
and against NEURON on the same problem (10 fibers x 1481 nodes, 100 um, Am 500 1/cm, Cm 1 uF/cm^2,
sigma_eff 3.828 mS/cm, 6.3 degC), one core each. Prints, asserts nothing.

  (a) the paper's steps: ours Heun 1.5 us, CN 1 us, Strang 3 us; NEURON dt 1 us (CN):
      wall time per simulated ms;
  (b) equal accuracy: each code at its largest step whose conduction velocity (CV) is within
      0.5 % of the converged CV (ours refined in dx and dt, Richardson-extrapolated; NEURON's
      own converged value printed beside it), wall time per simulated ms.

Usage: bench/fiber/run.py [BUILD_DIR]   (installs NEURON with apt-get if it is missing)
"""
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "build")
ours = os.path.join(build, "bin", "bench_fiber")
neuron = [sys.executable, os.path.join(here, "neuron_fiber.py")]


def value(cmd):
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[0] in ("cv", "wall_per_ms"):
            return float(parts[1])
    raise RuntimeError("no figure from %s: %s" % (cmd, out))


def ensure_neuron():
    try:
        import neuron  # noqa: F401
    except ImportError:
        print("NEURON missing: apt-get install -y python3-neuron", flush=True)
        subprocess.run(["apt-get", "install", "-y", "python3-neuron"], check=True,
                       env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"), stdout=subprocess.DEVNULL)


def ours_cv(dts, hh=0.01):
    return value([ours, "cv", str(hh), repr(dts / 2), repr(dts), repr(dts)])


def main():
    subprocess.run([ours], check=True)
    ensure_neuron()
    print("\n(a) the paper's steps, 10 fibers x 1481 nodes, one core")
    a_ours = value([ours, "run", "0.0015", "0.001", "0.003", "2"])
    a_neuron = value(neuron + ["perf", "0.001", "1"])
    print("  ours   Heun 1.5 us, CN 1 us, Strang 3 us: %.3f s per simulated ms" % a_ours)
    print("  NEURON dt 1 us, secondorder 2:             %.3f s per simulated ms" % a_neuron)
    print("  speed-up %.1fx (target >= 3x)" % (a_neuron / a_ours))

    print("\n(b) equal accuracy: CV within 0.5 % of the converged CV")
    c1 = value([ours, "cv", "0.005", "0.0005", "0.001", "0.001"])
    c2 = value([ours, "cv", "0.0025", "0.00025", "0.0005", "0.0005"])
    converged = c2 + (c2 - c1) / 3
    n_conv = value(neuron + ["cv", "0.0025", "0.0005"])
    print("  converged CV: ours %.5f m/s (h 50, 25 um, Richardson); NEURON at 25 um, dt 0.5 us: %.5f m/s" % (converged, n_conv))
    band = 0.005 * converged

    def largest(label, steps, cv_of):
        best = None
        for dt in steps:
            cv = cv_of(dt)
            ok = abs(cv - converged) <= band
            print("  %-6s dt %7.4f ms: CV %.5f m/s (%+.3f %%)%s" % (label, dt, cv, 100 * (cv / converged - 1), "" if ok else "  outside"))
            if ok:
                best = dt
            elif best is not None:
                break
        return best

    b_ours_dt = largest("ours", [0.003, 0.006, 0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04], ours_cv)
    b_neuron_dt = largest("NEURON", [0.001, 0.0025, 0.005, 0.01, 0.02, 0.025, 0.03, 0.035, 0.04, 0.05, 0.1],
                          lambda dt: value(neuron + ["cv", "0.01", repr(dt)]))
    b_ours = value([ours, "run", repr(b_ours_dt / 2), repr(b_ours_dt), repr(b_ours_dt), "5"])
    b_neuron = value(neuron + ["perf", repr(b_neuron_dt), "5"])
    print("  ours   Strang dt %g ms (Heun dt/2, CN dt): %.4f s per simulated ms" % (b_ours_dt, b_ours))
    print("  NEURON dt %g ms:                          %.4f s per simulated ms" % (b_neuron_dt, b_neuron))
    print("  speed-up %.1fx (target > 1x, aim 3x)" % (b_neuron / b_ours))


if __name__ == "__main__":
    main()
