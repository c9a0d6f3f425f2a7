#!/usr/bin/env bash
# test_output_lock.sh BINARY SOURCE_DIR WORK_DIR: one run per output directory, output paths.
# - a run holds DIR/muscle-emg.lock from before its first write to its end: a second run, an
#   --overwrite or a --restart of the directory meanwhile is refused at once (exit 2) naming the
#   holder's pid, and the first run's files are byte-identical across the refusals (the first run
#   is paused with SIGSTOP while they are tried) and, once it ends, equal to an undisturbed run's;
# - two runs started together on one directory: one runs, the other is refused;
# - a run killed with kill -9 leaves no stale lock;
# - a run refused on input leaves nothing behind (no folder, no lock file, no run.log);
# - output paths: under a regular file, a dangling symlink, in /proc, a 300-character folder
#   name, beyond PATH_MAX, beyond Open MPI's MPI-IO file name buffer (which a 4,000-character
#   path overflowed: "buffer overflow detected"): exit 2, one line naming the path.
set -uo pipefail
bin=$1 src=$2 work=$3
py=/usr/bin/python3
compare="$src/tests/system/restart/compare_runs.py"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

args=("$src/inputs/demo.yaml" --set simulation.end_time=3 --set fibers.count_x=7 --set fibers.count_y=7
  --set geometry.width=0.18cm --set geometry.height=0.18cm --set output.interval=0.1ms --set volume.dt=0.25ms
  --set electrodes.grids[0].columns=2)
run() { "$bin" "${args[@]}" "$@"; }
hashes() { (cd "$1" && find . -type f ! -name muscle-emg.lock | sort | xargs sha256sum); }
# refused NAME PATTERN ARGS...: the run exits 2 with one error line matching PATTERN.
refused() {
  local name=$1 pattern=$2
  shift 2
  local err status
  err=$("$@" 2>&1 >/dev/null)
  status=$?
  if [ $status -ne 2 ] || [ "$(grep -c . <<<"$err")" -ne 1 ] || ! grep -q -- "$pattern" <<<"$err"; then
    fail "$name: exit $status: $err"
  else
    ok "$name: ${err:0:230}"
  fi
}
wait_for() { for _ in $(seq 300); do [ -e "$1" ] && return 0; sleep 0.1; done; return 1; }

run --output ref >ref.log 2>&1 || fail "reference run: $(tail -3 ref.log)"

# A run paused while it writes: everything else is refused, its files untouched.
( exec "$bin" "${args[@]}" --output busy --set simulation.end_time=6 ) >busy.log 2>&1 &
pid=$!
wait_for busy/fibers.h5 || fail "the first run wrote no fibers.h5"
kill -STOP $pid
sleep 0.2
before=$(hashes busy)
grep -q "^pid $pid on host" busy/muscle-emg.lock || fail "the lock file does not name pid $pid: $(cat busy/muscle-emg.lock)"
refused "second run on a busy directory" "busy: another run is writing there (pid $pid on host" run --output busy
refused "--overwrite of a busy directory" "busy: another run is writing there (pid $pid" run --output busy --overwrite
refused "--restart of a busy directory" "busy: another run is writing there (pid $pid" run --restart busy
[ "$(hashes busy)" = "$before" ] && ok "the busy run's files are byte-identical after the refusals" ||
  fail "a refused run changed the busy run's files"
kill -CONT $pid
wait $pid || fail "the busy run ended with $?: $(tail -3 busy.log)"
rm -rf ref6 && run --output ref6 --set simulation.end_time=6 >ref6.log 2>&1 || fail "reference run of 6 ms"
$py "$compare" ref6 busy || fail "the busy run's output differs from an undisturbed run's"
[ ! -e busy/muscle-emg.lock ] || fail "the lock file stays after the run"

# Two runs started together: one runs to the end, the other is refused at once.
run --output pair >pair1.log 2>&1 &
p1=$!
run --output pair >pair2.log 2>&1 &
p2=$!
wait $p1; s1=$?
wait $p2; s2=$?
if [ "$s1$s2" = "02" ] || [ "$s1$s2" = "20" ]; then
  loser=$([ $s1 = 2 ] && echo pair1.log || echo pair2.log)
  grep -q "another run is writing there\|holds an earlier run" $loser && ok "two runs together: one ran, one refused ($(grep -o 'another run is writing there\|holds an earlier run' $loser))" ||
    fail "two runs together: the refusal says $(cat $loser)"
  $py "$compare" ref pair || fail "two runs together: the output differs from an undisturbed run's"
else
  fail "two runs together ended $s1 and $s2: $(tail -2 pair1.log) $(tail -2 pair2.log)"
fi

# kill -9: the kernel releases the lock; the next --overwrite runs.
( exec "$bin" "${args[@]}" --output killed --set simulation.end_time=6 ) >killed.log 2>&1 &
pid=$!
wait_for killed/fibers.h5
kill -KILL $pid
wait $pid 2>/dev/null
[ -e killed/muscle-emg.lock ] || fail "kill -9: the lock file should stay (unlocked)"
run --output killed --overwrite --set simulation.end_time=0.5 >killed2.log 2>&1 && ok "kill -9 left no stale lock: --overwrite ran" ||
  fail "after kill -9: $(tail -2 killed2.log)"

# Refused on input: nothing left behind.
refused "bad input, new folder" "fibers.count_x" run --output new/deeper --set fibers.count_x=-1
[ ! -e new ] && ok "bad input left no folder" || fail "bad input left $(find new)"
mkdir empty
refused "bad input, existing folder" "fibers.count_x" run --output empty --set fibers.count_x=-1
[ -z "$(ls -A empty)" ] && ok "bad input left the existing folder empty" || fail "bad input left $(ls -A empty)"

# Output paths: one located line each, exit 2, nothing created.
printf 'x' >a_file
refused "under a regular file" "a_file/sub: cannot create the directory" run --output a_file/sub
ln -s nowhere dangling
refused "a dangling symlink" "dangling: is a dangling symbolic link" run --output dangling
refused "in /proc" "/proc/muscle-emg-test: cannot create the directory" run --output /proc/muscle-emg-test
refused "a 300-character folder name" "a folder name of 300 characters" run --output "$(printf 'n%.0s' $(seq 300))"
long=$($py -c "print('/'.join(['d' * 199] * 20))")
refused "a 4000-character path (MPI-IO's buffer)" "(3999 characters): the path is too long: its files' paths" run --output "$long"
mid=$($py -c "print('/'.join(['m' * 99] * 3))")
refused "a 300-character path (MPI-IO's buffer)" "more than the 238 that Open MPI's parallel I/O takes" run --output "$mid"
longer=$($py -c "print('/'.join(['e' * 199] * 21))")
refused "a 4200-character path (beyond PATH_MAX)" "characters long (absolute)" run --output "$longer"
ls -d d* m* e* n* >/dev/null 2>&1 && fail "a refused path left folders: $(ls -d d* m* e* n* 2>/dev/null | cut -c1-40)"
exit $failures
