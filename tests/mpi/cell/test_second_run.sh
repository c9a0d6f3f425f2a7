#!/usr/bin/env bash
# test_second_run.sh MPIRUN NP TEST_BINARY: three processes (NP ranks each) load the toy plugin
# from one fresh cache given by MUSCLE_EMG_CACHE: the first compiles, the second finds it there
# and compiles nothing; after the source file changes (here: the cache entry is removed, as a
# changed file's new key would miss) the third compiles again.
set -euo pipefail
mpirun=$1 np=$2 bin=$3
cache=$(mktemp -d "${TMPDIR:-/tmp}/plugin-second-run-XXXXXX")
trap 'rm -rf "$cache"' EXIT
export MUSCLE_EMG_CACHE=$cache
run() { "$mpirun" "$np" "$bin" --use-colour no "one run's load of the toy plugin from the default cache" | grep '^plugin:'; }
first=$(run)
second=$(run)
echo "first run:  $first"
echo "second run: $second"
[[ $first == "plugin: compiled yes, library $cache/cell-kernels/"* ]] || { echo "FAIL: the first run did not compile into MUSCLE_EMG_CACHE"; exit 1; }
[[ $second == "plugin: compiled no, library $cache/cell-kernels/"* ]] || { echo "FAIL: the second run compiled"; exit 1; }
library=${first#*library }
rm -rf "$(dirname "$library")"
third=$(run)
echo "third run:  $third"
[[ $third == "plugin: compiled yes, library $library" ]] || { echo "FAIL: a missing library was not compiled again"; exit 1; }
echo "ok"
