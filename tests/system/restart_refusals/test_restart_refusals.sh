#!/usr/bin/env bash
# test_restart_refusals.sh BINARY SOURCE_DIR WORK_DIR: restarts refused before they touch a file.
# An interrupted run (stopped after its first checkpoint) is copied for each case and damaged in
# one way; --restart must exit 2 with one error line naming what is wrong, and leave every file
# byte-identical (sha256 of the whole directory before and after):
# - a completed run restarted without a longer simulation.end_time (it used to rerun from its
#   last checkpoint and rewrite fibers.h5, volume.h5, summary.json, exit 0);
# - a checkpoint record of an unknown format version;
# - a record whose time does not fit its step count;
# - an output the checkpoint continues deleted (was MPI_ABORT), or shorter than the record says.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../support/system_test.sh"
args=("${small_run[@]}" --set simulation.end_time=2 --set checkpoint.interval=1ms)
run() { "$bin" "${args[@]}" "$@"; }
hashes() { (cd "$1" && find . -type f | sort | xargs sha256sum); }
# refused NAME DIR PATTERN [ARGS]: --restart DIR exits 2, one error line matching PATTERN, DIR unchanged.
refused() {
  local name=$1 dir=$2 pattern=$3
  shift 3
  local before err status
  before=$(hashes "$dir")
  err=$(run --restart "$dir" "$@" 2>&1 >/dev/null)
  status=$?
  if [ $status -ne 2 ] || [ "$(grep -c . <<<"$err")" -ne 1 ] || ! grep -q -- "$pattern" <<<"$err"; then
    fail "$name: exit $status: $err"
  elif [ "$(hashes "$dir")" != "$before" ]; then
    fail "$name: refused, but files changed: $(diff <(echo "$before") <(hashes "$dir") | head -4)"
  else
    ok "$name: ${err:0:200}"
  fi
}
# record DIR PYTHON: edits the checkpoint's JSON record (the variable r) in place.
record() {
  $py - "$1/checkpoint.h5" "$2" <<'PY'
import h5py, json, sys, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    r = json.loads(f["record"][()].decode())
    exec(sys.argv[2])
    del f["record"]
    f["record"] = np.bytes_(json.dumps(r) + " ")  # fixed-length; the reader ends it with a NUL
PY
}

MUSCLE_EMG_FAULT=sigterm-at-checkpoint run --output stopped >stopped.log 2>&1
[ $? -eq 75 ] && [ -e stopped/checkpoint.h5 ] || fail "the interrupted run: $(tail -2 stopped.log)"
run --output done >done.log 2>&1 || fail "the completed run: $(tail -2 done.log)"

refused "a completed run" done "simulation.end_time: the run in done is complete (t = 2.001 ms, summary.json)"
cp -a stopped format && record format 'r["format"] = 2'
refused "an unknown record format" format "format/checkpoint.h5: the checkpoint's record has format 2 (expected format 1"
cp -a stopped counters && record counters 'r["time"] = 1.9'
refused "a time beyond the step count" counters "its counters do not fit this scenario"
cp -a stopped deleted && rm deleted/fibers.h5
refused "a deleted fibers.h5" deleted "continues deleted/fibers.h5 ([0-9]* steps), which is missing"
cp -a stopped longer && record longer 'r["outputs"]["emg"] = 99999'
refused "a record naming more samples than emg.h5 holds" longer "counts 99999 steps of longer/emg.h5, which holds"
# The untouched interrupted run still resumes (the checks refuse nothing that is right).
run --restart stopped >resume.log 2>&1 && ok "the intact checkpoint resumes" || fail "resume: $(tail -2 resume.log)"
exit $failures
