#!/usr/bin/env bash
# test_dry_run_time.sh BINARY SOURCE_DIR: the dry-run's run-time line gives a low/central/high
# range per simulated ms that is ordered, finite also with volume.dt 0 (no 3D solves: was
# "inf h"), with init and output times; the nodes line follows parallel.ranks_per_node; the
# placement line says whether each fiber's pz ranks share a node; scripts/submit's parser takes
# the range's high end for the time limit.
set -euo pipefail
bin=$1 src=$2
row10="$src/inputs/paper/row10_273529_fibers.yaml"
check() {  # check TEXT: the run time line is finite and ordered
  /usr/bin/python3 - "$1" <<'PY'
import re, sys
text = sys.argv[1]
assert "inf" not in text and "nan" not in text, text
line = next(l for l in text.splitlines() if l.startswith("run time"))
unit = {"s": 1, "min": 60, "h": 3600}
def seconds(m): return float(m[0]) * unit[m[1]]
nums = re.findall(r"([\d.]+(?:e[-+]?\d+)?) (s|min|h)\b", line)
total, low, high, per_ms, per_low, per_high = (seconds(m) for m in nums[:6])
assert low <= total <= high, line
assert per_low <= per_ms <= per_high, line
assert "init about" in line and "output about" in line, line
print(f"ok: {total:.3g} s ({low:.3g} to {high:.3g}), {per_ms:.3g} s per ms")
PY
}
demo=$("$bin" "$src/inputs/demo.yaml" --dry-run --set volume.dt=0)
check "$demo"
grep -q "3D 0 s" <<<"$demo" || { echo "volume.dt 0 still charges a 3D time"; exit 1; }
out=$("$bin" "$row10" --dry-run --ranks 27744 --set parallel.ranks_per_node=24)
check "$out"
grep -q "^nodes        1156 of 24 ranks" <<<"$out" || { echo "nodes line wrong: $(grep ^nodes <<<"$out")"; exit 1; }
grep -q "^placement    each fiber's 24 ranks share a node" <<<"$out" || { echo "placement line missing"; exit 1; }
# scripts/submit's parser: the time limit comes from the high end of the range.
/usr/bin/python3 - "$src/scripts/submit" "$out" <<'PY'
import importlib.machinery, importlib.util, sys
loader = importlib.machinery.SourceFileLoader("submit", sys.argv[1])
spec = importlib.util.spec_from_loader("submit", loader)
submit = importlib.util.module_from_spec(spec)
loader.exec_module(submit)
(px, py, pz), mib, seconds = submit.parse_dry_run(sys.argv[2])
assert (px, py, pz) == (34, 34, 24), (px, py, pz)
assert 100 < seconds < 200, seconds  # the high end, 2.1 min, not the central 25 s
print(f"ok: submit reads {seconds:.0f} s")
PY
