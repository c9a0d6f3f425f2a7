#!/usr/bin/env bash
# test_memory_growth.sh BINARY SOURCE_DIR WORK: the peak memory grows with the output steps a run
# writes (HDF5 keeps ~10 kB per step's group and datasets while the file is open), so a long run
# peaks higher than a short one. The demo for 3 ms with 4 and with 1001 output steps (few nodes
# per step, so the run stays cheap; the growth is per step, not per byte): the dry-run's memory
# per rank must cover the measured peak of both, and its output-step term must account for the
# measured growth (within 25 %). scripts/submit asks for the dry-run's figure + 25 %.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--set simulation.end_time=3 --set output.node_stride=20 --set output.fiber_stride=4)
results=()
for interval in 1 0.003; do
  estimate=$("$bin" "$src/inputs/demo.yaml" "${common[@]}" --set output.interval=$interval --dry-run |
             sed -n 's/^memory *about \([0-9.]*\) MiB per rank.*/\1/p')
  [ -n "$estimate" ] || { echo "no memory line in the dry-run"; exit 1; }
  "$bin" "$src/inputs/demo.yaml" "${common[@]}" --set output.interval=$interval --output "$work/i$interval" >/dev/null
  results+=("$estimate" "$work/i$interval/summary.json")
done
/usr/bin/python3 - "${results[@]}" <<'PY'
import json, sys
e_short, s_short, e_long, s_long = float(sys.argv[1]), sys.argv[2], float(sys.argv[3]), sys.argv[4]
peak = lambda f: json.load(open(f))["peak_memory_bytes"]["max"] / 2**20
p_short, p_long = peak(s_short), peak(s_long)
print(f"4 output steps: estimated {e_short:.1f} MiB, peak {p_short:.1f} MiB; "
      f"1001 steps: estimated {e_long:.1f} MiB, peak {p_long:.1f} MiB")
assert p_short <= e_short and p_long <= e_long, "the dry-run's memory is below the measured peak"
growth, modelled = p_long - p_short, e_long - e_short
print(f"growth with the steps: measured {growth:.1f} MiB, modelled {modelled:.1f} MiB")
assert 0.75 * modelled <= growth <= 1.25 * modelled, "the output-step term does not match the growth"
PY
