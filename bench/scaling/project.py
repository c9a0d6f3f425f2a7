"""Projects time per simulated ms and memory per rank for every row of the paper's Table 1.

project.py [BUILD_DIR]: for each scenario of inputs/paper/ at its rank count with 24 ranks per
node (HazelHen's XC40 nodes), runs the dry-run (--dry-run --ranks N --set
parallel.ranks_per_node=24) and prints what it projects: the dry-run's run-time model is the
projection (src/app/job_estimate.cpp, run_time_model; docs/performance.md, "Model"), so the two
cannot differ. Writes projection.json beside this script. Every figure it prints is a projection
from per-node costs measured on this machine (calibration.json), counts (tests/mpi/comm) and
assumed latencies and bandwidths (low/central/high).
"""
import json
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
src = os.path.join(here, "..", "..")
binary = os.path.join(sys.argv[1] if len(sys.argv) > 1 else os.path.join(src, "build"), "bin", "muscle-emg")
UNIT = {"s": 1.0, "min": 60.0, "h": 3600.0}
NUMBER = r"([\d.]+(?:e[-+]?\d+)?) (s|min|h)\b"
paper = {27744: "about 240 s (Fig. 3a: 0D + 1D + 3D, without init and output)"}


def seconds(match):
    return float(match[0]) * UNIT[match[1]]


print(f"{'fibers':>7s} {'ranks':>6s} {'split':>9s} {'fib nodes/rank':>14s} {'3D nodes/rank':>13s} "
      f"{'fibers s':>8s} {'1D msg s':>8s} {'3D s':>7s} {'s per ms (low-high)':>22s} {'memory/rank':>12s}  paper")
rows = []
for name in sorted(os.listdir(os.path.join(src, "inputs", "paper"))):
    path = os.path.join(src, "inputs", "paper", name)
    ranks = int(re.search(r"on ([\d,]+) ranks", open(path).read()).group(1).replace(",", ""))
    out = subprocess.run([binary, path, "--dry-run", "--ranks", str(ranks), "--set", "parallel.ranks_per_node=24"],
                         capture_output=True, text=True, check=True).stdout
    px, py, pz = map(int, re.search(r"decomposition (\d+) x (\d+) x (\d+)", out).groups())
    fmax = int(re.search(r"fiber nodes \d+\.\.(\d+)", out).group(1))
    vmax = int(re.search(r"3D nodes \d+\.\.(\d+)", out).group(1))
    memory = re.search(r"memory\s+about (\S+ \S+) per rank", out).group(1)
    fibers = int(re.search(r"= (\d+) fibers", out).group(1))
    line = next(l for l in out.splitlines() if l.startswith("run time"))
    per_ms = re.search(r"for [\d.]+ ms: (.*?) per simulated ms \((.*?) to (.*?); fibers (.*?), 1D messages and "
                       r"reduced solve (.*?), 3D (.*?)\)", line)
    low, central, high = (seconds(re.match(NUMBER, per_ms.group(g)).groups()) for g in (2, 1, 3))
    t_f, t_m, t_3d = (seconds(re.match(NUMBER, per_ms.group(g)).groups()) for g in (4, 5, 6))
    rows.append(dict(fibers=fibers, ranks=ranks, split=f"{px}x{py}x{pz}", fiber_nodes_per_rank=fmax,
                     volume_nodes_per_rank=vmax, seconds_fibers=t_f, seconds_1d_messages=t_m, seconds_3d=t_3d,
                     seconds_per_ms=central, seconds_per_ms_low=low, seconds_per_ms_high=high,
                     memory_per_rank=memory))
    print(f"{fibers:7d} {ranks:6d} {px:>3d}x{py}x{pz:<3d} {fmax:14d} {vmax:13d} {t_f:8.3f} {t_m:8.3f} {t_3d:7.3f} "
          f"{central:8.2f} ({low:.2f}-{high:.2f}) {memory:>12s}  {paper.get(ranks, '')}")
json.dump(rows, open(os.path.join(here, "projection.json"), "w"), indent=2)
