#!/usr/bin/env bash
# test_signals.sh BINARY SOURCE_DIR WORK_DIR: a stop signal at any moment ends the run with one
# message and status 75, in a state the resume (--restart DIR, what scripts/submit queues)
# continues to output equal to an uninterrupted run's. The signals are sent by the run itself at
# known moments (MUSCLE_EMG_FAULT=sigterm-at-PHASE, docs/checkpoint.md), on the last rank only,
# so that the ranks' agreement is tested too:
# - at start-up: right after PetscInitialize (SIGHUP: PETSc's own handler would abort with 59),
#   in each start-up phase, twice; the resume starts the run afresh (no checkpoint yet);
# - inside a checkpoint, SIGINT twice (a second Ctrl-C outside a checkpoint stops at once):
#   the checkpoint is complete, the run stops at its next agreement;
# - during a restart's start-up: the checkpoint stays byte-identical, the next restart finishes.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../support/system_test.sh"
compare="$src/tests/system/restart/compare_runs.py"

# The shared small motor-unit run with every output (tests/support/system_test.sh) and a probe.
args=("${small_run[@]}" --set simulation.end_time=2 --set "fiber.probes=[{i: 3, j: 3, position: 0.5}]")
run() { local np=$1; shift; "$src/tests/support/mpirun.sh" "$np" "$bin" "${args[@]}" "$@"; }

# stopped NP NAME FAULT PATTERN [ARGS]: the run stopped by FAULT exits 75 with exactly one line
# matching PATTERN (and no other error).
stopped() {
  local np=$1 name=$2 fault=$3 pattern=$4
  shift 4
  MUSCLE_EMG_FAULT=$fault run "$np" "$@" >"$name.log" 2>&1
  local status=$? count
  count=$(grep -c "$pattern" "$name.log")
  if [ $status -ne 75 ] || [ "$count" -ne 1 ] || grep -q "^error" "$name.log"; then
    fail "$fault ($np ranks): exit $status, $count lines '$pattern': $(grep -v '^motor\|^warning' "$name.log" | tail -3)"
    return 1
  fi
  ok "$fault ($np ranks): exit 75, $(grep -o "$pattern" "$name.log")"
}
# resumed NP NAME REF [--set ...]: --restart NAME (as the queued resume job) ends 0, output equal to REF's.
resumed() {
  local np=$1 name=$2 ref=$3
  shift 3
  run "$np" --restart "$name" "$@" >"$name.resume.log" 2>&1 || { fail "resume of $name: $(tail -3 "$name.resume.log")"; return; }
  $py "$compare" "$ref" "$name" || fail "$name resumed differs from $ref"
}

for np in 1 2; do
  run $np --output ref$np >ref$np.log 2>&1 || fail "reference run ($np ranks): $(tail -3 ref$np.log)"
  # Start-up: nothing computed; the resume starts afresh and ends as an uninterrupted run.
  faults="sighup-at-init sigterm-at-start sigusr1-at-mesh sigterm-twice-at-emg sigusr1-at-series sigterm-at-loop"
  [ $np = 1 ] || faults="sighup-at-init sigusr1-twice-at-emg sigterm-at-loop"  # the agreement of two ranks
  for fault in $faults; do
    name=${fault}_np$np
    stopped $np "$name" "$fault" "interrupted by SIG[A-Z0-9]* during start-up ([a-z_]*), before the first step" \
      --output "$name" || continue
    if ! $py -c "import json,sys; s=json.load(open('$name/summary.json')); sys.exit(not s['stopped_before_first_step'])"; then
      fail "$name: summary.json does not say the run stopped before its first step"
    fi
    resumed $np "$name" ref$np
    grep -q "stopped before its first step (summary.json): starting it afresh" "$name.resume.log" ||
      fail "$name: the resume does not say it starts afresh"
  done
  # SIGINT twice inside a checkpoint: the checkpoint is not cut; the run stops after it.
  name=ckpt_np$np
  if stopped $np "$name" sigint-twice-at-checkpoint "interrupted by SIGINT at t = [0-9.]* ms: checkpoint written" \
    --output "$name" --set checkpoint.interval=1ms; then
    # A restart's start-up stopped (twice): the checkpoint is byte-identical, the next restart ends.
    before=$(sha256sum "$name/checkpoint.h5")
    stopped $np "${name}_restart" sigterm-twice-at-fibers \
      "interrupted by SIGTERM during the restart's start-up (fibers), before its first step: the checkpoint" \
      --restart "$name" --set checkpoint.interval=1ms
    [ "$(sha256sum "$name/checkpoint.h5")" = "$before" ] || fail "$name: a stopped restart changed checkpoint.h5"
    resumed $np "$name" ref$np --set checkpoint.interval=1ms
  fi
done
exit $failures
