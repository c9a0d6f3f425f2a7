#!/usr/bin/env bash
# test_output_stride.sh BINARY SOURCE_DIR WORK: runs stride.yaml without and with output strides
# (every 3rd fiber, every 4th node) on 1 rank and on 2 ranks split across x and along z, then
# checks them with check_stride.py (h5py, meshio); the dry-run's sizes; a restart with other
# strides (refused, located) and with the same ones (continues).
set -euo pipefail
bin=$1 src=$2 work=$3
here="$src/tests/system/output_stride"
rm -rf "$work" && mkdir -p "$work"
run="$src/tests/support/mpirun.sh"
strides=(--set output.fiber_stride=3 --set output.node_stride=4)
x=(--set parallel.px=2 --set parallel.py=1 --set parallel.pz=1)
z=(--set parallel.px=1 --set parallel.py=1 --set parallel.pz=2)
"$run" 1 "$bin" "$here/stride.yaml" --output "$work/all_np1" >/dev/null
"$run" 1 "$bin" "$here/stride.yaml" --output "$work/kept_np1" "${strides[@]}" >/dev/null
"$run" 2 "$bin" "$here/stride.yaml" --output "$work/all_np2x" "${x[@]}" >/dev/null
"$run" 2 "$bin" "$here/stride.yaml" --output "$work/kept_np2x" "${x[@]}" "${strides[@]}" >/dev/null
"$run" 2 "$bin" "$here/stride.yaml" --output "$work/all_np2z" "${z[@]}" >/dev/null
"$run" 2 "$bin" "$here/stride.yaml" --output "$work/kept_np2z" "${z[@]}" "${strides[@]}" \
  --set checkpoint.interval=0.4ms >/dev/null

fail() { echo "FAIL: $*"; exit 1; }
# The dry-run: 3 x 4 of 7 x 10 fibers, 13 of 49 nodes, 4 fields (Vm and the gates) of 8 B.
"$run" 1 "$bin" "$here/stride.yaml" --dry-run "${strides[@]}" >"$work/dry.txt"
grep -q "^output       4.9 KiB per fiber output step" "$work/dry.txt" || { cat "$work/dry.txt"; fail "dry-run size"; }
grep -q "^fibers.h5    every 3rd fiber in x and y, every 4th node along: 156 of 3430 fiber nodes" "$work/dry.txt" ||
  { cat "$work/dry.txt"; fail "dry-run strides line"; }

# refused WHAT PATTERN ARGS...: the run of ARGS exits 2 with the error line PATTERN on stderr.
refused() {
  local what=$1 pattern=$2 status
  shift 2
  set +e
  "$@" 2>"$work/refused.err" >/dev/null
  status=$?
  set -e
  [ "$status" -eq 2 ] || fail "$what: exit $status"
  grep -q "^error: $pattern" "$work/refused.err" || { cat "$work/refused.err"; fail "$what: message"; }
}

# A node stride that keeps one node along: located, exit 2, nothing written, --dry-run too.
for mode in "--output $work/bad" "--dry-run"; do
  refused "node_stride 49 ($mode)" \
    "--set:1:20: output.node_stride: 49 keeps one node of the 49 along each fiber, no element (expected at most fibers.elements = 48)" \
    "$run" 1 "$bin" "$here/stride.yaml" $mode --set output.node_stride=49
done
[ ! -e "$work/bad" ] || fail "node_stride 49: output written"

# A restart with other strides is refused where they are set; with the same ones it continues
# (the run is complete at 1 ms: extended to 1.25 ms, it recomputes from the last checkpoint, at
# 0.8 ms, and appends to fibers.h5).
for other in "output.fiber_stride=2" "output.node_stride=1"; do
  refused "restart with $other" "--set:[0-9]*:[0-9]*: ${other%%=*}: differs from the checkpoint" \
    "$run" 2 "$bin" "$here/stride.yaml" --restart "$work/kept_np2z" "${z[@]}" "${strides[@]}" --set "$other"
done
cp -r "$work/kept_np2z" "$work/kept_np2z_extended"
"$run" 2 "$bin" "$here/stride.yaml" --restart "$work/kept_np2z_extended" "${z[@]}" "${strides[@]}" \
  --set simulation.end_time=1.25ms >/dev/null
exec /usr/bin/python3 "$here/check_stride.py" "$work"
