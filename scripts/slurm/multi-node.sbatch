#!/usr/bin/env bash
# muscle-emg on several nodes: here 4 nodes of 24 ranks. Check the decomposition and the memory
# per rank of the job first (each fiber's ranks must share a node: pz divides the ranks per node):
#   build/bin/muscle-emg SCENARIO.yaml --dry-run --ranks 96 --set parallel.ranks_per_node=24
# then put --nodes, --ntasks-per-node and --mem-per-cpu below and submit:
#   sbatch multi-node.sbatch SCENARIO.yaml [--set key=value ...] [--output DIR]
# scripts/submit SCENARIO.yaml --ranks 96 --ranks-per-node 24 does both and queues a resume job.
# A cancelled, preempted or timed-out run ends with status 75 after a checkpoint; resume with
#   sbatch multi-node.sbatch SCENARIO.yaml [--set key=value ...] --output DIR --restart DIR
# Block placement (srun --distribution=block:block in job.sh) keeps consecutive ranks on one
# node. Signals, exit statuses, resuming: docs/cluster.md.
#SBATCH --job-name=muscle-emg
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=24
#SBATCH --exclusive
#SBATCH --time=04:00:00
#SBATCH --signal=USR1@300
#SBATCH --output=%x-%j.out
# The muscle-emg folder: MUSCLE_EMG_ROOT, else two levels above this template's own path
# (sbatch runs a copy of it; the job's Command is the original path and the arguments).
self=$([ -n "${SLURM_JOB_ID:-}" ] && scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=//p')
[ $# -eq 0 ] || self=${self%" $*"}
export MUSCLE_EMG_TEMPLATE=${self:-$0} # for the resume line job.sh prints
export MUSCLE_EMG_ROOT=${MUSCLE_EMG_ROOT:-$(cd "$(dirname "$MUSCLE_EMG_TEMPLATE")/../.." && pwd)}
[ -x "$MUSCLE_EMG_ROOT/scripts/slurm/job.sh" ] || { echo "no $MUSCLE_EMG_ROOT/scripts/slurm/job.sh: set MUSCLE_EMG_ROOT to the muscle-emg folder" >&2; exit 2; }
exec "$MUSCLE_EMG_ROOT/scripts/slurm/job.sh" "$@"
