#!/usr/bin/env bash
# test_motor_output.sh BINARY HERE WORK: motor.yaml on 1 rank and on 2 ranks (split across and
# along the fibers), then an independent check with /usr/bin/python3 (h5py, matplotlib).
set -euo pipefail
bin=$1 here=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
run="$here/../../support/mpirun.sh"
"$run" 1 "$bin" "$here/motor.yaml" --output "$work/np1" >/dev/null
"$run" 2 "$bin" "$here/motor.yaml" --output "$work/np2x" --set parallel.px=2 --set parallel.py=1 --set parallel.pz=1 >/dev/null
"$run" 2 "$bin" "$here/motor.yaml" --output "$work/np2z" --set parallel.px=1 --set parallel.py=1 --set parallel.pz=2 >/dev/null
exec /usr/bin/python3 "$here/check_motor_output.py" "$here/../../../scripts" "$work/np1" "$work/np2x" "$work/np2z"
