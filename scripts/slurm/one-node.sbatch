#!/usr/bin/env bash
# muscle-emg on one node. Copy it, edit the #SBATCH lines, submit from the folder the output
# should go under (or let scripts/submit size the job from --dry-run and queue its resume job):
#   sbatch one-node.sbatch SCENARIO.yaml [--set key=value ...] [--output DIR]
# Cancelled, preempted or at its time limit, the run writes a checkpoint and the job ends with
# status 75; resume it (same --set options) with
#   sbatch one-node.sbatch SCENARIO.yaml [--set key=value ...] --output DIR --restart DIR
# How to run on a cluster, signals and exit statuses: docs/cluster.md.
#SBATCH --job-name=muscle-emg
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=2
#SBATCH --time=00:30:00
#SBATCH --signal=USR1@120
#SBATCH --output=%x-%j.out
# The muscle-emg folder: MUSCLE_EMG_ROOT, else two levels above this template's own path
# (sbatch runs a copy of it; the job's Command is the original path and the arguments).
self=$([ -n "${SLURM_JOB_ID:-}" ] && scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=//p')
[ $# -eq 0 ] || self=${self%" $*"}
export MUSCLE_EMG_TEMPLATE=${self:-$0} # for the resume line job.sh prints
export MUSCLE_EMG_ROOT=${MUSCLE_EMG_ROOT:-$(cd "$(dirname "$MUSCLE_EMG_TEMPLATE")/../.." && pwd)}
[ -x "$MUSCLE_EMG_ROOT/scripts/slurm/job.sh" ] || { echo "no $MUSCLE_EMG_ROOT/scripts/slurm/job.sh: set MUSCLE_EMG_ROOT to the muscle-emg folder" >&2; exit 2; }
exec "$MUSCLE_EMG_ROOT/scripts/slurm/job.sh" "$@"
