#!/usr/bin/env bash
# test_output.sh BINARY HERE WORK: run small.yaml on 1 rank and on 2 ranks (split along z and
# along y), then compare and read back with /usr/bin/python3 (h5py, meshio).
set -euo pipefail
bin=$1 here=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
run="$here/../../support/mpirun.sh"
"$run" 1 "$bin" "$here/small.yaml" --output "$work/np1" >/dev/null
"$run" 2 "$bin" "$here/small.yaml" --output "$work/np2z" --set parallel.px=1 --set parallel.py=1 --set parallel.pz=2 >/dev/null
"$run" 2 "$bin" "$here/small.yaml" --output "$work/np2y" --set parallel.px=1 --set parallel.py=2 --set parallel.pz=1 >/dev/null
exec /usr/bin/python3 "$here/check_output.py" "$work/np1" "$work/np2z" "$work/np2y"
