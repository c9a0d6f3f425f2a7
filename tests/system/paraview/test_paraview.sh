#!/usr/bin/env bash
# test_paraview.sh BINARY SOURCE WORK: runs the output test scenario on 2 ranks and opens its
# XDMF files with ParaView's Xdmf3 reader (pvpython, no display needed).
set -euo pipefail
bin=$1 src=$2 work=$3
command -v pvpython >/dev/null || { echo "pvpython not installed: skipped"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
"$src/tests/support/mpirun.sh" 2 "$bin" "$src/tests/system/output/small.yaml" --output "$work/out" >/dev/null
pvpython "$src/tests/system/paraview/read_xdmf.py" "$work/out"
