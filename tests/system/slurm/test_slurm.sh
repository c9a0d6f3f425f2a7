#!/usr/bin/env bash
# test_slurm.sh BINARY SOURCE WORK: on a private single-node SLURM (private_slurm.sh), a job
# submitted by scripts/submit is cancelled mid-run (plain scancel: SIGTERM), writes a checkpoint
# and ends with status 75; the resume job scripts/submit queued behind it continues the run;
# its EMG (and final fiber state) equal those of an uninterrupted job on the same 2 ranks
# (check_resumed.py). The scenario lives outside inputs/ (the templates must find muscle-emg
# whatever folder the scenario is in). Exit 77 (skipped) only where SLURM cannot start at all.
set -euo pipefail
bin=$1 src=$2 work=$3
here=$src/tests/system/slurm
python=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work/elsewhere"
# The private SLURM lives in its own 0755 folder under /tmp, not in the build tree: munged needs
# a+x on every folder above its socket, which a clone inside a 0700 folder (mktemp -d, /root)
# does not give. /tmp, not $TMPDIR, which may be a private 0700 folder too.
base=$(mktemp -d -p /tmp muscle-emg-slurm.XXXXXX)
chmod 755 "$base"
cluster=$base/cluster
cleanup() { "$here/private_slurm.sh" stop "$cluster"; rm -rf "$base"; }
trap cleanup EXIT
status=0
"$here/private_slurm.sh" start "$cluster" || status=$?
[ "$status" -eq 0 ] || { [ "$status" -eq 77 ] && echo "skipped: SLURM cannot start here"; exit "$status"; }
export SLURM_CONF=$cluster/slurm.conf
# The templates take muscle-emg from the source tree's build/ unless told otherwise: this build's.
export MUSCLE_EMG_ROOT=$work/root
mkdir -p "$MUSCLE_EMG_ROOT/bin" && ln -s "$src/scripts" "$MUSCLE_EMG_ROOT/scripts" && ln -s "$bin" "$MUSCLE_EMG_ROOT/bin/muscle-emg"

# The demo's first 12 ms (motor units fire from 1.2 ms on: the checkpoint carries their schedule).
# Long enough that the cancel, which follows the first checkpoint at 2 ms and a refused submit,
# comes well before the end: 6 ms ran out first once the demo's 3D got cheaper (1 s a run).
scenario=$work/elsewhere/muscle.yaml
cp "$src/inputs/demo.yaml" "$scenario"
# A checkpoint every 2 ms as well: the cancel comes after the first, the resume starts from the
# newer one the signal writes.
sets=(--set simulation.end_time=12ms --set output.interval=0.5ms --set volume.dt=1ms --set checkpoint.interval=2ms)
cd "$work"

job_state() { # JOB -> "STATE EXIT" from the job completion log, empty while the job is not done
  sed -n "s/^JobId=$1 .*JobState=\([A-Z_]*\) .* ExitCode=\([0-9]*\):.*/\1 \2/p" "$cluster/log/jobcomp.txt" 2>/dev/null
}
wait_done() { # JOB SECONDS: until the job and all its processes have ended (a cancelled job is
  # logged CANCELLED at once, then COMPLETING while its ranks write the checkpoint)
  local i
  for ((i = 0; i < $2 * 5; i++)); do
    case $(squeue -h -j "$1" -o %T 2>/dev/null) in
      PENDING | CONFIGURING | RUNNING | COMPLETING | *COMPLETING*) ;;
      *) [ -n "$(job_state "$1")" ] && return 0 ;;
    esac
    sleep 0.2
  done
  echo "job $1 did not end within $2 s: $(squeue 2>&1)" >&2
  return 1
}

# 0. A template submitted by hand finds muscle-emg from its own path (the scenario elsewhere).
if [ -x "$src/build/bin/muscle-emg" ]; then
  (unset MUSCLE_EMG_ROOT && sbatch --wait --output=by-hand.out "$src/scripts/slurm/one-node.sbatch" "$scenario" --dry-run >/dev/null) ||
    { cat by-hand.out; echo "the template did not run muscle-emg from its own folder" >&2; exit 1; }
  grep -q "(valid)" by-hand.out && echo "a template submitted by hand ran $src/build/bin/muscle-emg"
  # The multi-node template, squeezed onto the one node (sbatch options override #SBATCH lines).
  (unset MUSCLE_EMG_ROOT && sbatch --wait --nodes=1 --ntasks-per-node=2 --output=multi.out \
    "$src/scripts/slurm/multi-node.sbatch" "$scenario" --dry-run >/dev/null) && grep -q "(valid)" multi.out ||
    { cat multi.out; echo "the multi-node template did not run" >&2; exit 1; }
else
  echo "no $src/build/bin/muscle-emg: the template's own-path lookup is not tried"
fi

# 1. The uninterrupted run, by the same template and launcher (srun, 2 ranks).
start=$(date +%s)
"$src/scripts/submit" "$scenario" --ranks 2 --resumes 0 --output "$work/reference" "${sets[@]}" | tee submit-ref.txt
reference_job=$(sed -n 's/^submit: job \([0-9]*\) runs.*/\1/p' submit-ref.txt)
wait_done "$reference_job" 300
[ "$(job_state "$reference_job")" = "COMPLETED 0" ] || { cat reference-*.out muscle-*.out 2>/dev/null; echo "reference job: $(job_state "$reference_job")"; exit 1; }
echo "uninterrupted job: $(($(date +%s) - start)) s"

# 2. The same, cancelled mid-run, with its resume job queued behind it.
"$src/scripts/submit" "$scenario" --ranks 2 --output "$work/run" "${sets[@]}" | tee submit.txt
first=$(sed -n 's/^submit: job \([0-9]*\) runs.*/\1/p' submit.txt)
resume=$(sed -n 's/^submit: job \([0-9]*\) resumes.*/\1/p' submit.txt)
[ -n "$first" ] && [ -n "$resume" ] || { echo "scripts/submit did not report two jobs" >&2; exit 1; }
# Mid-run: once the first periodic checkpoint (t = 2 ms of 12) is there.
for ((i = 0; i < 1500; i++)); do
  [ -f "$work/run/checkpoint.h5" ] && break
  [ -z "$(job_state "$first")" ] || { echo "job $first ended before it was cancelled: $(job_state "$first")" >&2; cat ./*-"$first".out; exit 1; }
  sleep 0.2
done
# A second submit into the same folder is refused: nothing replaces a run's output.
if "$src/scripts/submit" "$scenario" --ranks 2 --output "$work/run" "${sets[@]}" --print >refused.txt 2>&1; then
  echo "scripts/submit accepted an output folder that holds a run" >&2
  exit 1
fi
scancel "$first"
echo "cancelled job $first at $(grep -c '<Time ' "$work/run/fibers.xdmf") of 25 output steps"
wait_done "$first" 60
cat ./*-"$first".out
# SLURM logs a cancelled job at the cancel, exit code 0: the job's own lines tell its status.
grep -q "^job $first: interrupted with a checkpoint" ./*-"$first".out ||
  { echo "cancelled job $first did not end with status 75 (interrupted, checkpoint written)" >&2; exit 1; }
grep -q -- "--restart" ./*-"$first".out || { echo "job $first did not say how to resume" >&2; exit 1; }

wait_done "$resume" 300
cat ./*-"$resume".out
[ "$(job_state "$resume")" = "COMPLETED 0" ] || { echo "resume job $resume: $(job_state "$resume")" >&2; exit 1; }
grep -q "restarted from the checkpoint" ./*-"$resume".out || { echo "job $resume did not restart from the checkpoint" >&2; exit 1; }
echo "interrupted + resumed jobs: $(($(date +%s) - start)) s since the reference started"

$python "$here/check_resumed.py" "$work/reference" "$work/run"
