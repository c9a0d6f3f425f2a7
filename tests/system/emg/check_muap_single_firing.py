"""check_muap_single_firing.py firings WORK | check WORK

A channel's MUAP template (scripts/emg_outputs.py: the spike-triggered average over a unit's
ground-truth firings) equals the unit's response to a single firing within the averaging noise.
Three runs of the demo muscle (7 x 7 fibers, 6 motor units, firings from files, test_muap_single_firing.sh):
  alone   unit U fires once, at T0, nothing else fires: its single response s (emg_outputs.py
          writes it as the template of a unit that fired once);
  mixed   U fires N times, every PERIOD from T0, while the other units fire at random: the
          template tau over those N firings;
  others  the other units' firings of `mixed` without U: the interference alone, c(t).
The fibers do not interact and phi_e is linear in Vm, so mixed = others + U's responses. Checked
at every channel (the needle and the grid's monopolar electrodes):
  1. superposition, exactly: tau - s equals the average of c over the N windows after U's firings
     (to the lead-field solves' tolerance and U's refractory after-effects, 2 % of s's peak);
  2. within the averaging noise: the RMS of tau - s over the window is below 3 sigma_c / sqrt(N),
     sigma_c the RMS of c about its mean over the record (independent windows: the noise of an
     average of N of them), and the correlation of tau with s is above the value that noise
     bound allows, 1 / sqrt(1 + (3 sigma_c / sqrt(N))^2 / var(s));
  3. the test can fail: sigma_c is at least a tenth of s's RMS at the needle (the others are
     active), and a template of N windows at times shifted by half a period (no firing of U)
     is not within the bound.
"""
import os
import subprocess
import sys

import h5py
import numpy as np
from firing_trains import background_firings, write_firing_csvs

U, UNITS = 5, 6  # the largest of 6 units (the size principle: about 19 of the 49 fibers)
T0, PERIOD, N = 1.008, 30.0, 3  # [ms] on the 48 us sample grid: firings at samples 21 + 625 k
WINDOW = (1.0, 10.0)  # [ms] before and after each firing, emg_outputs.py's default
END_ALONE, END_MIXED = T0 + WINDOW[1] + 0.1, T0 + (N - 1) * PERIOD + WINDOW[1] + 0.1


def write_firings(work):
    rng = np.random.default_rng(11)
    others = background_firings(rng, UNITS - 1, END_MIXED, 6.0, (5.0, 9.0))
    own = [(U, T0 + k * PERIOD) for k in range(N)]
    write_firing_csvs(work, (("alone", own[:1]), ("mixed", own + others), ("others", others)))
    print(f"{END_ALONE:.3f}ms {END_MIXED:.3f}ms")


def signals(run):
    with h5py.File(os.path.join(run, "emg.h5"), "r") as f:
        return f["time"][()], f["phi_e"][()]


def templates(run):
    with h5py.File(os.path.join(run, "muaps.h5"), "r") as f:
        return f["templates"][U], int(f["firings_used"][U]), f["window_time"][()]


def check(work):
    runs = {name: os.path.join(work, name) for name in ("alone", "mixed", "others")}
    for name in ("alone", "mixed"):
        subprocess.run([sys.executable, os.path.join(os.path.dirname(__file__), "../../../scripts/emg_outputs.py"),
                        runs[name], "--no-plots", "--window", *map(str, WINDOW)], check=True, stdout=subprocess.DEVNULL)
    s, used_alone, window = templates(runs["alone"])
    tau, used_mixed, window_mixed = templates(runs["mixed"])
    assert used_alone == 1 and used_mixed == N, (used_alone, used_mixed)
    assert np.allclose(window, window_mixed, rtol=0, atol=1e-9)
    t, mixed = signals(runs["mixed"])
    t_others, c = signals(runs["others"])
    assert np.array_equal(t, t_others)
    dt = t[1] - t[0]
    lo = int(round(-window[0] / dt))
    starts = [int(round((T0 + k * PERIOD - t[0]) / dt)) - lo for k in range(N)]
    interference = np.mean([c[a:a + len(window)] for a in starts], axis=0)  # [window, E]

    peak = np.max(np.abs(s), axis=0)
    superposition = np.max(np.abs(tau - s - interference), axis=0) / peak
    assert np.all(superposition < 0.02), f"template - single response - interference: {superposition} of the peak"

    sigma_c = np.sqrt(np.mean((c - c.mean(axis=0)) ** 2, axis=0))
    bound = 3.0 * sigma_c / np.sqrt(N)
    rms_s = np.sqrt(np.mean((s - s.mean(axis=0)) ** 2, axis=0))
    difference = np.sqrt(np.mean((tau - s) ** 2, axis=0))
    correlation = np.array([np.corrcoef(tau[:, e], s[:, e])[0, 1] for e in range(s.shape[1])])
    least = 1.0 / np.sqrt(1.0 + (bound / rms_s) ** 2)
    assert np.all(difference < bound), f"RMS(template - single) {difference} mV above 3 sigma/sqrt(N) {bound} mV"
    assert np.all(correlation > least), f"correlation {correlation} below {least}"

    assert sigma_c[0] > 0.1 * rms_s[0], f"the other units hardly interfere at the needle: {sigma_c[0]} vs {rms_s[0]} mV"
    shifted = [a + int(round(0.5 * PERIOD / dt)) for a in starts]
    wrong = np.mean([mixed[a:a + len(window)] for a in shifted if a + len(window) <= len(t)], axis=0)
    wrong_difference = np.sqrt(np.mean((wrong - s) ** 2, axis=0))
    assert np.any(wrong_difference > bound), "a template without U's firings passes the bound: the test cannot fail"

    rel = difference / rms_s
    print(f"MU {U}: template over {N} firings vs its single response at {s.shape[1]} channels: RMS difference "
          f"{rel.min():.3f}-{rel.max():.3f} of the response's RMS (bound 3 sigma/sqrt(N): "
          f"{(bound / rms_s).min():.3f}-{(bound / rms_s).max():.3f}), correlation >= {correlation.min():.4f}; "
          f"superposition to {superposition.max():.1e} of the peak")


if __name__ == "__main__":
    {"firings": write_firings, "check": check}[sys.argv[1]](sys.argv[2])
