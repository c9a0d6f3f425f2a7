"""Table and calibration of bench/scaling/run (arguments: its list of runs, the output directory)."""
import datetime
import json
import os
import platform
import socket
import sys

runs = [line.split() for line in open(sys.argv[1])]
out = sys.argv[2]
rows = []
for name, ranks, path in runs:
    s = json.load(open(path))
    t = {k: v["max"] for k, v in s["phase_seconds"].items()}
    end = s["scenario"]["simulation"]["end_time"]
    d = s["decomposition"]
    px, py, pz = d["px"], d["py"], d["pz"]
    fiber_nodes = s["dofs"]["fiber_nodes"] / (px * py * pz)
    volume_nodes = s["dofs"]["3D"] / (px * py * pz)
    steps = s["fiber"]["splitting_steps"]
    solves = s["solver_iterations"]["phi_e"]["solves"]
    per_ms = 1.0 / float(str(end).split()[0]) if not isinstance(end, (int, float)) else 1.0 / end
    rows.append(dict(name=name, ranks=int(ranks), decomposition=f"{px}x{py}x{pz}", fibers=s["dofs"]["fiber_nodes"] // 1480,
                     fiber_nodes_per_rank=fiber_nodes, volume_nodes_per_rank=volume_nodes, steps=steps, solves=solves,
                     seconds_0d=t.get("0D", 0), seconds_1d=t.get("1D", 0), seconds_3d=t.get("3D", 0),
                     seconds_init=t.get("init", 0), per_ms=per_ms,
                     gmres_mean=s["solver_iterations"]["phi_e"]["mean"], peak_mib=s["peak_memory_bytes"]["max"] / 2**20))
base = rows[0]
print(f"{'run':16s} {'ranks':>5s} {'split':>7s} {'fibers':>6s} {'nodes/rank':>10s} {'0D s/ms':>8s} {'1D s/ms':>8s} "
      f"{'3D s/ms':>8s} {'total':>7s} {'vs base':>7s} {'ns/node-step':>12s} {'GMRES':>5s} {'peak MiB':>8s}")
for r in rows:
    f = r["per_ms"]
    total = (r["seconds_0d"] + r["seconds_1d"] + r["seconds_3d"]) * f
    r["seconds_per_ms"] = total
    node_step = (r["seconds_0d"] + r["seconds_1d"]) / (r["steps"] * r["fiber_nodes_per_rank"])
    r["ns_per_fiber_node_step"] = 1e9 * node_step
    print(f"{r['name']:16s} {r['ranks']:5d} {r['decomposition']:>7s} {r['fibers']:6d} {r['fiber_nodes_per_rank']:10.0f} "
          f"{r['seconds_0d'] * f:8.2f} {r['seconds_1d'] * f:8.2f} {r['seconds_3d'] * f:8.2f} {total:7.2f} "
          f"{total / rows[0].get('seconds_per_ms', total):7.2f} {1e9 * node_step:12.1f} {r['gmres_mean']:5.1f} {r['peak_mib']:8.1f}")
b = rows[0]
calibration = {
    "machine": f"{socket.gethostname()} ({platform.processor() or platform.machine()}, "
               f"{os.cpu_count()} cores, {open('/proc/cpuinfo').read().split('model name')[1].split(':')[1].splitlines()[0].strip()})",
    "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
    "measured_by": "bench/scaling/run, the paper's row 1 on 1 rank",
    "seconds_per_fiber_node_step": (b["seconds_0d"] + b["seconds_1d"]) / (b["steps"] * b["fiber_nodes_per_rank"]),
    "seconds_per_volume_node_solve": b["seconds_3d"] / (max(b["solves"], 1) * b["volume_nodes_per_rank"]),
}
json.dump(calibration, open(os.path.join(out, "calibration.json"), "w"), indent=2)
json.dump(rows, open(os.path.join(out, "results.json"), "w"), indent=2)
print(f"calibration.json: {calibration['seconds_per_fiber_node_step'] * 1e9:.1f} ns per fiber node and step, "
      f"{calibration['seconds_per_volume_node_solve'] * 1e6:.2f} us per 3D node and solve ({calibration['machine']})")
