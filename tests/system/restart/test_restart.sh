#!/usr/bin/env bash
# test_restart.sh BINARY SOURCE_DIR WORK_DIR: runs stopped and resumed end to end.
# - SIGTERM mid-run (1 rank) and SIGUSR1 through mpirun (2 ranks): exit 75, one line saying how
#   to resume, summary.json "interrupted"; --restart gives output bitwise equal to an
#   uninterrupted run (fibers.h5, volume.h5, emg.h5, probes.h5, motor_units.h5, XDMF);
# - kill -9 at several moments: every file stays readable, the XDMF names only flushed steps,
#   and a restart from the last checkpoint again equals the uninterrupted run;
# - kill -9 inside a checkpoint write: the previous checkpoint is intact and resumes;
# - a 2-rank checkpoint resumed on 1 rank: equal within solver tolerance;
# - the firing record survives a restart: the warning that no fiber fired is right after it;
# - a restart with other physics is a located error (exit 2); output settings may change;
# - a rerun into an earlier run's directory is refused unless --overwrite.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../support/system_test.sh"

# A small motor-unit run with every output: 7 x 7 fibers, 30 units, probes, needle and grid.
args=("${small_run[@]}" --set simulation.end_time=8
  --set "fiber.probes=[{i: 3, j: 3, position: 0.5}, {i: 0, j: 6, position: 0.9}]" --set progress.interval=1s)
launch1=("$bin") launch2=(mpirun -n 2 "$bin")
run1() { "${launch1[@]}" "${args[@]}" "$@"; }
run2() { "${launch2[@]}" "${args[@]}" "$@"; }
# signal_run NP NAME INTERVAL SIGNAL DELAY [ARGS]: starts `runNP --output NAME` with a
# checkpoint every INTERVAL in the background (the run itself, not a shell around it, must get
# the signal), sends SIGNAL DELAY s after its first checkpoint exists (at most 60 s) and waits:
# the run's exit status in $status, its output in NAME.log.
signal_run() {
  local -n launch=launch$1
  local name=$2 interval=$3 signal=$4 delay=$5
  shift 5
  ( exec "${launch[@]}" "${args[@]}" --output "$name" --set checkpoint.interval="$interval" "$@" ) >"$name.log" 2>&1 &
  local pid=$!
  for _ in $(seq 600); do [ -e "$name/checkpoint.h5" ] && break; sleep 0.1; done
  sleep "$delay"
  kill -"$signal" $pid
  wait $pid 2>/dev/null
  status=$?
}
# resume NP NAME REFERENCE [COMPARE ARGS]: --restart NAME on NP ranks runs to the end and its
# output equals REFERENCE's (bitwise unless tolerances are given).
resume() {
  local np=$1 name=$2 reference=$3
  shift 3
  run$np --restart "$name" >"$name.restart.log" 2>&1 || fail "restart of $name: $(tail -3 "$name.restart.log")"
  $py "$here/compare_runs.py" "$reference" "$name" "$@" || fail "$name + restart differs from $reference"
}
# interrupt NP NAME SIGNAL REFERENCE: stopped by SIGNAL mid-run: exit 75, the line saying how
# to resume, summary.json "interrupted"; then resumed to the end, equal to REFERENCE.
interrupt() {
  local np=$1 name=$2 signal=$3 reference=$4
  signal_run "$np" "$name" 2ms "$signal" 0
  if [ $status -ne 75 ] || ! grep -q "interrupted by SIG$signal at t = .* resume with: .*--restart $name" "$name.log"; then
    fail "SIG$signal ($np ranks): exit $status: $(tail -2 "$name.log")"
  elif ! $py -c "import json,sys; s=json.load(open('$name/summary.json')); sys.exit(s['state']!='interrupted')"; then
    fail "SIG$signal ($np ranks): summary.json not marked interrupted"
  else
    ok "SIG$signal ($np ranks): exit 75, $(grep -o "interrupted by SIG$signal at t = [0-9.]* ms" "$name.log")"
  fi
  resume "$np" "$name" "$reference"
}

run1 --output ref1 >ref1.log 2>&1 || fail "reference run (1 rank): $(tail -3 ref1.log)"
run2 --output ref2 >ref2.log 2>&1 || fail "reference run (2 ranks): $(tail -3 ref2.log)"

# SIGTERM mid-run (1 rank); SIGUSR1 through mpirun (what SLURM's --signal sends, 2 ranks).
interrupt 1 term TERM ref1
interrupt 2 usr1 USR1 ref2

# kill -9 at several moments after the first checkpoint: readable files, then a restart.
for delay in 0.3 1.1 2.3; do
  signal_run 1 kill_$delay 1ms KILL $delay
  $py "$here/check_readable.py" kill_$delay || fail "kill -9 after $delay s left unreadable files"
  if grep -q '"state": "completed"' kill_$delay/summary.json 2>/dev/null; then
    # On a loaded machine the run may end before the kill: a restart of a finished run is refused.
    err=$(run1 --restart kill_$delay 2>&1 >/dev/null)
    [[ $? -eq 2 && "$err" == *"is complete"* ]] || fail "restart of the completed kill_$delay: $err"
    $py "$here/compare_runs.py" ref1 kill_$delay || fail "kill_$delay (completed) differs from ref1"
  else
    resume 1 kill_$delay ref1
  fi
done

# kill -9 inside the second checkpoint's write: the first stays and resumes.
MUSCLE_EMG_FAULT=kill-in-checkpoint run1 --output inckpt --set checkpoint.interval=2ms >inckpt.log 2>&1
if [ ! -e inckpt/checkpoint.h5.tmp ] || [ -e inckpt/checkpoint.h5 ]; then
  fail "kill in the first checkpoint write: expected only checkpoint.h5.tmp"
else
  # The first checkpoint itself was cut: nothing complete to resume from is the right answer.
  run1 --restart inckpt >inckpt.restart.log 2>&1
  status=$?
  if [ $status -ne 2 ] || ! grep -q "no complete checkpoint" inckpt.restart.log; then
    fail "restart without a complete checkpoint: exit $status: $(tail -2 inckpt.restart.log)"
  else
    ok "a checkpoint cut during its first write: restart refused ($(grep -o 'no complete checkpoint[^(]*' inckpt.restart.log))"
  fi
fi
# A second attempt: the first checkpoint completes, the fault strikes the second.
rm -rf inckpt2
run1 --output inckpt2 --set checkpoint.interval=2ms --set simulation.end_time=3 >/dev/null 2>&1
MUSCLE_EMG_FAULT=kill-in-checkpoint run1 --restart inckpt2 --set checkpoint.interval=2ms >inckpt2.log 2>&1
if [ ! -e inckpt2/checkpoint.h5 ] || [ ! -e inckpt2/checkpoint.h5.tmp ]; then
  fail "kill in a checkpoint write: expected the old checkpoint and the cut one beside it"
fi
resume 1 inckpt2 ref1

# A 2-rank checkpoint resumed on 1 rank: within solver tolerance (phi_e rtol 1e-6).
run2 --output across --set checkpoint.interval=3ms --set simulation.end_time=4 >/dev/null 2>&1 ||
  fail "2-rank run for the cross-rank restart"
resume 1 across ref1 --rtol 1e-5 --atol 1e-4

# The firing record travels with the checkpoint (the warning that no fiber fired covers the whole
# run). Stimulated at one end at 0 ms, a fiber's near end fires before the checkpoint at 2 ms and
# its far end (1 cm away) only after the restart: no warning, also with the two ends on two ranks
# (pz = 2) and on another rank count. A stimulus below threshold: the restarted run still warns.
cat > fire.yaml <<'YAML'
simulation: {end_time: 2.1 ms}
output: {interval: 1 ms, volume: false}
volume: {dt: 0 ms}
checkpoint: {interval: 2 ms}
geometry: {length: 1 cm}
fibers: {count_x: 4, count_y: 4, elements: 99}
fiber:
  stimuli:
    - {times: [0 ms], position: 0}
YAML
fire_case() {  # NAME NP NP_RESTART warn|quiet [--set ...]: the restarted run warns or not
  local name=$1 np=$2 np_restart=$3 expect=$4
  shift 4
  "$src/tests/support/mpirun.sh" "$np" "$bin" fire.yaml --output "$name" "$@" >"$name.log" 2>&1 ||
    fail "firing record $name: first part: $(tail -2 "$name.log")"
  "$src/tests/support/mpirun.sh" "$np_restart" "$bin" fire.yaml --restart "$name" --set simulation.end_time=8 "$@" \
    >"$name.restart.log" 2>&1 || fail "firing record $name: restart: $(tail -2 "$name.restart.log")"
  local warned=quiet
  grep -q "warning: no fiber fired" "$name.restart.log" && warned=warn
  if [ "$warned" != "$expect" ]; then
    fail "firing record $name ($np -> $np_restart ranks): expected $expect, the restart says: $(grep warning "$name.restart.log")"
  else
    ok "firing record $name ($np -> $np_restart ranks): $expect after the restart"
  fi
}
fire_case fired_z 2 2 quiet --set parallel.px=1 --set parallel.py=1 --set parallel.pz=2
fire_case fired_1to2 1 2 quiet
fire_case never 1 1 warn --set "fiber.stimuli[0].amplitude=20"
grep -q "warning: no fiber fired" fired_z.log || fail "firing record: the first part (far ends not yet reached) should warn"

# A restart with other physics: a located error; output settings may change.
err=$(run1 --restart term --set fiber.dt_splitting=6us --set fiber.dt_0d=3us 2>&1 >/dev/null)
status=$?
if [ $status -ne 2 ] || [[ "$err" != *"--set:"*"fiber.dt_"*"differs from the checkpoint"* ]]; then
  fail "restart with other physics: exit $status: $err"
else
  ok "restart with other physics: $err"
fi
run1 --restart term --set simulation.end_time=9 --set output.interval=0.2ms >extend.log 2>&1 ||
  fail "restart extending the run with another output interval: $(tail -3 extend.log)"

# A rerun into an earlier run's directory: refused, nothing touched; --overwrite replaces it.
before=$(stat -c %Y ref1/summary.json)
err=$(run1 --output ref1 2>&1 >/dev/null)
status=$?
if [ $status -ne 2 ] || [[ "$err" != *"holds an earlier run"*"--overwrite"* ]] || [ "$(stat -c %Y ref1/summary.json)" != "$before" ]; then
  fail "rerun into an earlier run: exit $status: $err"
else
  ok "rerun into an earlier run: $err"
fi
printf 'x' > a_file
err=$(run1 --output a_file 2>&1 >/dev/null)
status=$?
[ $status -eq 2 ] && [[ "$err" == *"a_file: is not a directory"* ]] || fail "--output a file: exit $status: $err"
run1 --output ref1 --overwrite --set simulation.end_time=1 >/dev/null 2>&1 || fail "--overwrite"
[ ! -e ref1/checkpoint.h5 ] && $py -c "import h5py,sys; sys.exit(bool(h5py.File('ref1/fibers.h5')['time'][-1] > 1.01))" ||
  fail "--overwrite left the earlier run's files"
exit $failures
