#!/usr/bin/env bash
# The 3D share of a demo run: runs inputs/demo.yaml (2 ranks) and prints each phase's time
# from summary.json and the 3D part's share of the total (target < 20 %).
# Usage: bench/volume/demo_share.sh [BUILD_DIR] [extra muscle-emg arguments]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
shift || true
out=$(mktemp -d)
"$here/../../tests/support/mpirun.sh" 2 "$build/bin/muscle-emg" "$here/../../inputs/demo.yaml" --output "$out" "$@" >/dev/null
/usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
phases = {k: v["max"] for k, v in s["phase_seconds"].items()}
total = phases.get("total", sum(v for k, v in phases.items() if k != "total"))
for k, v in sorted(phases.items()):
    print(f"{k:8s} {v:8.3f} s")
it = s.get("solver_iterations", {}).get("phi_e", {})
print(f"3D share of the run: {100 * phases['3D'] / total:.1f} % (target < 20 %); "
      f"{it.get('solves', 0)} phi_e solves, {it.get('mean', 0):.1f} GMRES iterations each")
PY
rm -rf "$out"
