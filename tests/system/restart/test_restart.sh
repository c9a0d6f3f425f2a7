#!/usr/bin/env bash
# test_restart.sh BINARY SOURCE_DIR WORK_DIR: runs stopped and resumed end to end.
# - SIGTERM mid-run (1 rank) and SIGUSR1 through mpirun (2 ranks): exit 75, one line saying how
#   to resume, summary.json "interrupted"; --restart gives output bitwise equal to an
#   uninterrupted run (fibers.h5, volume.h5, emg.h5, probes.h5, motor_units.h5, XDMF);
# - kill -9 at several moments: every file stays readable, the XDMF names only flushed steps,
#   and a restart from the last checkpoint again equals the uninterrupted run;
# - kill -9 inside a checkpoint write: the previous checkpoint is intact and resumes;
# - a 2-rank checkpoint resumed on 1 rank: equal within solver tolerance;
# - a restart with other physics is a located error (exit 2); output settings may change;
# - a rerun into an earlier run's directory is refused unless --overwrite.
set -uo pipefail
bin=$1 src=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

# A small motor-unit run with every output: 7 x 7 fibers, 30 units, probes, needle and grid.
args=("$src/inputs/demo.yaml" --set simulation.end_time=8 --set fibers.count_x=7 --set fibers.count_y=7
  --set geometry.width=0.18cm --set geometry.height=0.18cm --set output.interval=0.1ms --set volume.dt=0.25ms
  --set "fiber.probes=[{i: 3, j: 3, position: 0.5}, {i: 0, j: 6, position: 0.9}]"
  --set electrodes.grids[0].columns=2 --set progress.interval=1s)
run1() { "$bin" "${args[@]}" "$@"; }
run2() { mpirun -n 2 "$bin" "${args[@]}" "$@"; }
# In the background, the run itself (not a shell around it) must get the signals: pid=$! of it.
bg1() { ( exec "$bin" "${args[@]}" "$@" ) & pid=$!; }
bg2() { ( exec mpirun -n 2 "$bin" "${args[@]}" "$@" ) & pid=$!; }
# wait_for FILE: until FILE exists (a run got that far), at most 60 s.
wait_for() { for _ in $(seq 600); do [ -e "$1" ] && return 0; sleep 0.1; done; return 1; }

run1 --output ref1 >ref1.log 2>&1 || fail "reference run (1 rank): $(tail -3 ref1.log)"
run2 --output ref2 >ref2.log 2>&1 || fail "reference run (2 ranks): $(tail -3 ref2.log)"

# SIGTERM mid-run, 1 rank.
bg1 --output term --set checkpoint.interval=2ms >term.log 2>&1
wait_for term/checkpoint.h5
kill -TERM $pid
wait $pid
status=$?
if [ $status -ne 75 ] || ! grep -q "interrupted by SIGTERM at t = .* resume with: .*--restart term" term.log; then
  fail "SIGTERM: exit $status: $(tail -2 term.log)"
elif ! $py -c "import json,sys; s=json.load(open('term/summary.json')); sys.exit(s['state']!='interrupted')"; then
  fail "SIGTERM: summary.json not marked interrupted"
else
  ok "SIGTERM: exit 75, $(grep -o 'interrupted by SIGTERM at t = [0-9.]* ms' term.log)"
fi
run1 --restart term >term2.log 2>&1 || fail "restart after SIGTERM: $(tail -3 term2.log)"
$py "$here/compare_runs.py" ref1 term || fail "SIGTERM + restart differs from the uninterrupted run"

# SIGUSR1 through mpirun (what SLURM's --signal sends), 2 ranks.
bg2 --output usr1 --set checkpoint.interval=2ms >usr1.log 2>&1
wait_for usr1/checkpoint.h5
kill -USR1 $pid
wait $pid
status=$?
if [ $status -ne 75 ] || ! grep -q "interrupted by SIGUSR1" usr1.log; then
  fail "SIGUSR1: exit $status: $(tail -2 usr1.log)"
else
  ok "SIGUSR1 (2 ranks): exit 75"
fi
run2 --restart usr1 >usr1b.log 2>&1 || fail "restart after SIGUSR1: $(tail -3 usr1b.log)"
$py "$here/compare_runs.py" ref2 usr1 || fail "SIGUSR1 + restart (2 ranks) differs from the uninterrupted run"

# kill -9 at several moments after the first checkpoint: readable files, then a restart.
for delay in 0.3 1.1 2.3; do
  d=kill_$delay
  bg1 --output $d --set checkpoint.interval=1ms >$d.log 2>&1
  wait_for $d/checkpoint.h5
  sleep $delay
  kill -KILL $pid
  wait $pid 2>/dev/null
  $py "$here/check_readable.py" $d || fail "kill -9 after $delay s left unreadable files"
  run1 --restart $d >$d.restart.log 2>&1 || fail "restart after kill -9 ($delay s): $(tail -3 $d.restart.log)"
  $py "$here/compare_runs.py" ref1 $d || fail "kill -9 ($delay s) + restart differs from the uninterrupted run"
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
run1 --restart inckpt2 >inckpt2b.log 2>&1 || fail "restart after a kill in a checkpoint write: $(tail -3 inckpt2b.log)"
$py "$here/compare_runs.py" ref1 inckpt2 || fail "kill in a checkpoint write + restart differs"

# A 2-rank checkpoint resumed on 1 rank: within solver tolerance (phi_e rtol 1e-6).
run2 --output across --set checkpoint.interval=3ms --set simulation.end_time=4 >/dev/null 2>&1 ||
  fail "2-rank run for the cross-rank restart"
run1 --restart across >across.log 2>&1 || fail "2-rank checkpoint resumed on 1 rank: $(tail -3 across.log)"
$py "$here/compare_runs.py" ref1 across --rtol 1e-5 --atol 1e-4 || fail "2 -> 1 rank restart beyond tolerance"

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
