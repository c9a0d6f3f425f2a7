# Sourced by the system tests' scripts (BINARY SOURCE_DIR WORK_DIR): a fresh WORK_DIR as the
# working directory, MPI allowed as root and oversubscribed, and the ok/fail report (the script
# ends with `exit $failures`). The small motor-unit run with every output that the restart,
# signal and lock tests share is in `small_run` (7 x 7 fibers, 30 units, needle and grid).
set -uo pipefail
bin=$1 src=$2 work=$3
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }
small_run=("$src/inputs/demo.yaml" --set fibers.count_x=7 --set fibers.count_y=7 --set geometry.width=0.18cm
  --set geometry.height=0.18cm --set output.interval=0.1ms --set volume.dt=0.25ms --set electrodes.grids[0].columns=2)
