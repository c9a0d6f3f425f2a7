#!/usr/bin/env bash
# A SLURM job script template for muscle-emg. Copy it, edit the #SBATCH lines, submit:
#   sbatch scripts/slurm/muscle-emg.sbatch inputs/demo.yaml [--set key=value ...]
# Check the scenario and the per-rank memory first, without a job:
#   build/bin/muscle-emg my.yaml --dry-run --ranks 96 --set parallel.ranks_per_node=24
#SBATCH --job-name=muscle-emg
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=2
#SBATCH --time=00:30:00
#SBATCH --output=muscle-emg-%j.out
set -euo pipefail
scenario=${1:?usage: sbatch muscle-emg.sbatch SCENARIO.yaml [muscle-emg options]}
shift
root=${MUSCLE_EMG_ROOT:-$(cd "$(dirname "$scenario")/.." && pwd)}
out=${MUSCLE_EMG_OUTPUT:-output/${SLURM_JOB_NAME:-muscle-emg}-${SLURM_JOB_ID:-local}}
# Every fiber's ranks on one node: tell the decomposition rule how many ranks a node has.
per_node=${SLURM_NTASKS_PER_NODE:-${SLURM_CPUS_ON_NODE:-1}}
# Debian's Open MPI is built with PMIx only: srun --mpi=pmix (pmi2/none fail in MPI_Init).
# Block placement (the default) keeps consecutive ranks, hence each fiber, on one node.
exec srun --mpi=pmix --distribution=block:block "$root/build/bin/muscle-emg" "$scenario" \
  --output "$out" --set parallel.ranks_per_node="$per_node" "$@"
