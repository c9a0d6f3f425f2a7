#!/usr/bin/env bash
# corpus.sh BINARY SOURCE_DIR WORK_DIR RANKS [--loose]: runs every case of cases.txt for real
# (no --dry-run) on RANKS ranks and checks that each is rejected cleanly: exit status 2, one
# "error:" line holding the case's expected located message, nothing in the output directory,
# done within the time limit. --loose drops the message check (to count clean rejections of
# a build whose messages differ). CORPUS_DRY_RUN=1 runs each case with --dry-run instead, which
# must reject it the same way. CORPUS_EVERY=N runs every N-th case only (N=3 at 2 ranks in ctest:
# every class of mistake has several cases, so each class still runs at 2 ranks). Prints one line per case and the count; exits 1 on a failure.
set -uo pipefail
bin=$1 src=$2 work=$3 ranks=$4 mode=${5:-strict}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
cp "$here/base.yaml" base.yaml
source "$here/files.sh"
run() {
  if [ "$ranks" -eq 1 ]; then timeout -k 5 "$limit" "$bin" "$@"; else
    timeout -k 5 "$limit" mpirun --oversubscribe -n "$ranks" "$bin" "$@"; fi
}
limit=${CORPUS_TIME_LIMIT:-60}
total=0 clean=0
while IFS='|' read -r name expected args; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  seen=$((${seen:-0} + 1))
  # CORPUS_EVERY=N: every N-th case only, from a rotating start (CI's time budget at 2 ranks).
  [ $(( (seen + ${CORPUS_OFFSET:-0}) % ${CORPUS_EVERY:-1} )) -eq 0 ] || continue
  total=$((total + 1))
  rm -rf out
  eval "set -- $args"
  if [ -n "${CORPUS_DRY_RUN:-}" ]; then
    [[ " $* " == *" --ranks "* && " $* " != *" --dry-run "* ]] && { total=$((total - 1)); continue; }
    [[ " $* " != *" --dry-run "* ]] && set -- "$@" --dry-run
  fi
  err=$(run "$@" --output out 2>&1 >/dev/null </dev/null)  # mpirun would eat the case list
  status=$?
  why=""
  if [ $status -eq 124 ] || [ $status -eq 137 ]; then why="hung (killed after ${limit} s)"
  elif [ $status -ne 2 ]; then why="exit $status"
  elif [ -e out ]; then why="wrote $(ls out | tr '\n' ' ')"
  elif [ "$(grep -c '^error:' <<<"$err")" -ne 1 ]; then why="$(grep -c '^error:' <<<"$err") error lines"
  elif [ "$mode" != --loose ] && [[ "$err" != *"error: $expected"* && "$err" != *"error: "*"$expected"* ]]; then
    why="message lacks '$expected'"
  elif [ "$mode" != --loose ] && ! grep -Eq '^error: ([^ :]+:[0-9]+:[0-9]+: |[^ :]+: |command line: )' <<<"$err"; then
    why="message not located"
  fi
  if [ -z "$why" ]; then clean=$((clean + 1)); echo "ok   $name: $(head -c 300 <<<"$err" | head -1)"
  else echo "FAIL $name: $why: $(head -c 300 <<<"$err" | tr '\n' ' ')"; fi
  rm -rf out
done < "$here/cases.txt"
echo "$clean of $total bad inputs rejected cleanly on $ranks rank(s)"
[ "$clean" -eq "$total" ]
