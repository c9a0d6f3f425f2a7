"""Projects time per simulated ms and memory per rank for every row of the paper's Table 1.

project.py [BUILD_DIR]: for each scenario of inputs/paper/, the dry-run (--dry-run --ranks N)
gives the decomposition, the most fiber and 3D nodes on one rank and the memory per rank; the
model below turns them into seconds per simulated ms with the per-node costs measured on this
machine (calibration.json, results.json of bench/scaling/run). Written down in
docs/performance.md; every figure it prints is a projection.

  T = S (n_f c_f + m_1D) + N_3D it (n_v c_it + L_it)
  S     = 1 ms / 3 us = 333 splitting steps per ms
  n_f   = fiber nodes on the most loaded rank (dry-run), c_f = measured 0D + 1D cost per node-step
  m_1D  = the partition method's step cost when fibers are cut (pz > 1): one Allgather over the
          pz ranks of a node, alpha_node log2(pz), plus the reduced system's forward and back
          substitution, 2 (2 pz)^2 flops per fiber at 1 GFlop/s
  N_3D  = 3D solves per ms (volume.dt = 0.5 ms: 2), it = GMRES iterations per solve (measured 59-124
          on the paper's elongated small-row elements; 15 assumed once the 3D elements are about
          cubic, as the demo's 8-9 on cubic-ish elements suggest)
  n_v   = 3D nodes on the most loaded rank, c_it = measured cost per node and iteration
  L_it  = latency per iteration: ~10 reductions (GMRES orthogonalization, AMG coarse levels)
          of alpha_net log2(P) each
"""
import json
import math
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
src = os.path.join(here, "..", "..")
binary = os.path.join(sys.argv[1] if len(sys.argv) > 1 else os.path.join(src, "build"), "bin", "muscle-emg")
cal = json.load(open(os.path.join(here, "calibration.json")))
results = {r["name"]: r for r in json.load(open(os.path.join(here, "results.json")))}
base = results["row01_np1"]
c_f = cal["seconds_per_fiber_node_step"]
c_it = base["seconds_3d"] / (base["solves"] * base["gmres_mean"] * base["volume_nodes_per_rank"])
ALPHA_NODE, ALPHA_NET, FLOPS = 1e-6, 2e-6, 1e9  # assumed cluster latencies [s], flop rate
S, N_3D = 1.0 / 0.003, 2
paper = {27744: "about 4 min (Fig. 3a: 0D + 1D + 3D, without init and output)"}
print(f"c_f = {c_f * 1e9:.1f} ns per fiber node-step, c_it = {c_it * 1e9:.1f} ns per 3D node-iteration "
      f"(measured, {cal['machine']}, {cal['date']})")
print(f"{'fibers':>7s} {'ranks':>6s} {'split':>9s} {'fib nodes/rank':>14s} {'3D nodes/rank':>13s} {'GMRES':>5s} "
      f"{'0D+1D s':>8s} {'1D msg s':>8s} {'3D s':>7s} {'total s/ms':>10s} {'memory/rank':>12s}  paper")
rows = []
for name in sorted(os.listdir(os.path.join(src, "inputs", "paper"))):
    path = os.path.join(src, "inputs", "paper", name)
    ranks = int(re.search(r"on ([\d,]+) ranks", open(path).read()).group(1).replace(",", ""))
    out = subprocess.run([binary, path, "--dry-run", "--ranks", str(ranks)], capture_output=True, text=True,
                         check=True).stdout
    px, py, pz = map(int, re.search(r"decomposition (\d+) x (\d+) x (\d+)", out).groups())
    fmax = int(re.search(r"fiber nodes \d+\.\.(\d+)", out).group(1))
    vmax = int(re.search(r"3D nodes \d+\.\.(\d+)", out).group(1))
    memory = re.search(r"memory\s+about (\S+ \S+) per rank", out).group(1)
    fibers = int(re.search(r"= (\d+) fibers", out).group(1))
    across = 4.0 / ((math.isqrt(fibers) - 1) / 3)  # 3D element width at the belly [cm]
    it = {49: base["gmres_mean"], 169: results["row02_np2"]["gmres_mean"]}.get(fibers, 15.0 if across < 0.1 else 60.0)
    fibers_per_rank = fibers / (px * py)
    m_1d = (ALPHA_NODE * math.log2(pz) + fibers_per_rank * 2 * (2 * pz) ** 2 / FLOPS) if pz > 1 else 0.0
    t_f = S * fmax * c_f
    t_m = S * m_1d
    t_3d = N_3D * it * (vmax * c_it + 10 * ALPHA_NET * math.log2(max(ranks, 2)))
    total = t_f + t_m + t_3d
    rows.append(dict(fibers=fibers, ranks=ranks, split=f"{px}x{py}x{pz}", fiber_nodes_per_rank=fmax,
                     volume_nodes_per_rank=vmax, gmres=it, seconds_fibers=t_f, seconds_1d_messages=t_m,
                     seconds_3d=t_3d, seconds_per_ms=total, memory_per_rank=memory))
    print(f"{fibers:7d} {ranks:6d} {px:>3d}x{py}x{pz:<3d} {fmax:14d} {vmax:13d} {it:5.0f} {t_f:8.2f} {t_m:8.3f} "
          f"{t_3d:7.2f} {total:10.2f} {memory:>12s}  {paper.get(ranks, '')}")
json.dump(rows, open(os.path.join(here, "projection.json"), "w"), indent=2)
