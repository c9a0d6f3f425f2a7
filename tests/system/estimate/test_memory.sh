#!/usr/bin/env bash
# test_memory.sh BINARY SOURCE_DIR WORK: for 1 and 2 ranks, the memory per rank --dry-run
# --ranks N states is within 25 % of the peak resident memory the real run measures (the
# largest rank's, summary.json peak_memory_bytes.max), for a run where the solvers' memory is
# most of it (1.4 M fiber nodes, 60 k 3D nodes), and one where the 3D is (286 k 3D nodes).
set -euo pipefail
bin=$1 src=$2 work=$3
here="$src/tests/system/estimate"
rm -rf "$work" && mkdir -p "$work"
run="$src/tests/support/mpirun.sh"
for variant in fibers volume; do
  extra=()
  [ "$variant" = volume ] && extra=(--set fibers.elements=297
                                    --set volume.stride_across=1 --set volume.stride_along=1)
  for np in 1 2; do
    estimate=$("$bin" "$here/memory.yaml" "${extra[@]}" --dry-run --ranks "$np" | sed -n 's/^memory *about \([0-9.]*\) MiB per rank.*/\1/p')
    [ -n "$estimate" ] || { echo "no memory line in the dry-run"; exit 1; }
    "$run" "$np" "$bin" "$here/memory.yaml" "${extra[@]}" --output "$work/${variant}_np$np" >/dev/null
    /usr/bin/python3 - "$work/${variant}_np$np/summary.json" "$estimate" "$variant" "$np" <<'PY'
import json, sys
peak = json.load(open(sys.argv[1]))["peak_memory_bytes"]["max"] / 2**20
estimate = float(sys.argv[2])
ratio = estimate / peak
print(f"{sys.argv[3]}-heavy, {sys.argv[4]} rank(s): estimated {estimate:.1f} MiB, measured peak {peak:.1f} MiB ({100 * (ratio - 1):+.0f} %)")
assert 0.75 <= ratio <= 1.25, "the estimate is off by more than 25 %"
PY
  done
done
