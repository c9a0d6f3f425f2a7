#!/usr/bin/env bash
# The body of the SLURM job templates (one-node.sbatch, multi-node.sbatch); runs inside the job:
#   job.sh SCENARIO.yaml [muscle-emg options: --set k=v ... --output DIR --restart DIR]
# - The executable is MUSCLE_EMG_ROOT/build/bin/muscle-emg (or MUSCLE_EMG_ROOT/bin/muscle-emg,
#   or muscle-emg on PATH), whatever folder the scenario is in.
# - Without --output or --restart the output goes to the scenario's output.directory (or a
#   --set output.directory=...), else to a new folder named for the scenario and the job
#   (SCENARIO-JOBID under output/); muscle-emg refuses a folder holding an earlier run unless
#   --restart or --overwrite is given, and one another run is writing into.
# - Ranks start with srun --mpi=pmix (Debian's Open MPI has PMIx only), block placement: the
#   ranks of one fiber are consecutive, so they share a node.
# - SIGTERM (scancel, time limit) and SIGUSR1 (--signal=USR1@N) reach the ranks through srun:
#   each finishes its step, writes a checkpoint and exits 75. This shell waits for them (a
#   batch shell that died first would have the job's processes killed before the checkpoint),
#   forwards a USR1 that only it received (--signal=B:USR1@N, scancel -b), and prints how to
#   resume. Its exit status is muscle-emg's: 0 done, 2 bad input, 75 interrupted with a
#   checkpoint (docs/cluster.md).
set -uo pipefail

scenario=${1:?usage: job.sh SCENARIO.yaml [muscle-emg options]}
shift
root=${MUSCLE_EMG_ROOT:?job.sh: set MUSCLE_EMG_ROOT to the muscle-emg folder (the one holding build/bin/muscle-emg)}
exe=
for candidate in "$root/build/bin/muscle-emg" "$root/bin/muscle-emg" "$(command -v muscle-emg || true)"; do
  [ -n "$candidate" ] && [ -x "$candidate" ] && { exe=$candidate; break; }
done
[ -n "$exe" ] || { echo "job.sh: no muscle-emg executable under $root/build/bin or $root/bin, nor on PATH (build it: $root/scripts/setup)" >&2; exit 2; }
[ -f "$scenario" ] || { echo "job.sh: scenario $scenario not found (relative paths are from the submit folder $(pwd))" >&2; exit 2; }

output=
restart=
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  case ${args[i]} in
    --output) output=${args[i + 1]:-} ;;
    --output=*) output=${args[i]#--output=} ;;
    --restart) restart=${args[i + 1]:-} ;;
    --restart=*) restart=${args[i]#--restart=} ;;
  esac
done
if [ -z "$output" ] && [ -z "$restart" ]; then
  # The scenario's own output.directory (or a --set of it) is where the run writes; without one,
  # a new folder named for the scenario and the job.
  for a in "${args[@]}"; do
    case $a in output.directory=*) output=${a#output.directory=} ;; esac
  done
  if [ -z "$output" ]; then
    output=$(/usr/bin/python3 -c 'import sys, yaml
d = yaml.safe_load(open(sys.argv[1])) or {}
print(((d.get("output") or {}) if isinstance(d, dict) else {}).get("directory") or "")' "$scenario" 2>/dev/null || true)
  fi
  if [ -z "$output" ]; then
    name=$(basename "$scenario")
    output=output/${name%.*}-${SLURM_JOB_ID:-$$}
    args+=(--output "$output")
  fi
fi
run_dir=${restart:-$output}

jobid=${SLURM_JOB_ID:-none}
# A queued resume job whose run has finished meanwhile (scripts/submit --resumes K) has nothing to do.
if [ -n "$restart" ] && grep -q '"state": *"completed"' "$restart/summary.json" 2>/dev/null; then
  echo "job $jobid: the run in $restart is complete: nothing to resume"
  exit 0
fi
echo "job $jobid: $exe $scenario ${args[*]} on ${SLURM_NTASKS:-?} ranks, ${SLURM_JOB_NUM_NODES:-?} node(s); output $run_dir"

launcher=(srun --mpi=pmix --distribution=block:block --kill-on-bad-exit=1)
[ -n "${SLURM_JOB_ID:-}" ] || launcher=(mpirun --oversubscribe) # outside SLURM (a try on a workstation)

"${launcher[@]}" "$exe" "$scenario" "${args[@]}" &
pid=$!
trap 'echo "job $jobid: SIGTERM: muscle-emg checkpoints and stops"' TERM
trap 'echo "job $jobid: SIGUSR1: muscle-emg checkpoints and stops"; kill -USR1 "$pid" 2>/dev/null' USR1
# wait returns early when a trapped signal arrives: wait again until the launcher has ended.
status=0
while :; do
  wait "$pid"
  status=$?
  kill -0 "$pid" 2>/dev/null || break
done
trap - TERM USR1

case $status in
  0) echo "job $jobid: done, output in $run_dir" ;;
  75)
    echo "job $jobid: interrupted with a checkpoint in $run_dir; resume with:"
    resume=("${args[@]}")
    [ -n "$restart" ] || resume+=(--restart "$run_dir")
    echo "  sbatch ${MUSCLE_EMG_TEMPLATE:-TEMPLATE} $scenario ${resume[*]}"
    ;;
  *) echo "job $jobid: muscle-emg ended with status $status (see $run_dir/run.log)" ;;
esac
exit "$status"
