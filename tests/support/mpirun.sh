#!/usr/bin/env bash
# mpirun.sh NP PROGRAM [ARGS...]: runs PROGRAM on NP ranks, the same way as root or not,
# with more ranks than cores allowed. The MPI environment is set here, not by ctest
# (Catch2 v2's discovery passes only one ENVIRONMENT variable).
set -euo pipefail
np=$1
shift
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=1
# Ranks that wait in a collective yield the core (tests often run more ranks than cores).
export OMPI_MCA_mpi_yield_when_idle=1
export OMPI_MCA_hwloc_base_binding_policy=none
exec mpirun --oversubscribe -n "$np" "$@"
