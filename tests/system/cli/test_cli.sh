#!/usr/bin/env bash
# test_cli.sh BINARY SOURCE_DIR WORK_DIR: every kind of bad input gives
# "error: FILE:LINE:COL: key: what (expected ...)", exit status 2, and no output directory.
set -uo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
failures=0

# expect_error NAME EXPECTED_SUBSTRING ARGS...: exit 2, message on stderr, no output written.
expect_error() {
  local name=$1 expected=$2
  shift 2
  rm -rf out
  local err
  err=$("$bin" "$@" --output out 2>&1 >/dev/null)
  local status=$?
  if [ $status -ne 2 ]; then echo "FAIL $name: exit $status, expected 2 ($err)"; failures=$((failures + 1)); return; fi
  if [[ "$err" != *"$expected"* ]]; then echo "FAIL $name: '$err' lacks '$expected'"; failures=$((failures + 1)); return; fi
  if [[ "$err" != error:* ]]; then echo "FAIL $name: message does not start with 'error:'"; failures=$((failures + 1)); return; fi
  if [ -e out ]; then echo "FAIL $name: output directory written"; failures=$((failures + 1)); return; fi
  echo "ok   $name: $err"
}

cp "$src/inputs/demo.yaml" good.yaml
printf 'geometry:\n  length: [1, 2\n' > syntax.yaml
printf 'geometry:\n  length: two cm\n' > type.yaml
printf 'geometry:\n  length: -2 cm\n' > range.yaml
printf 'geometry:\n  lenght: 2 cm\n' > unknown.yaml
printf 'geometry:\n  length: 2 s\n' > unit.yaml
printf 'fibers:\n  count_x: 8\n' > stride.yaml

expect_error syntax "syntax.yaml:3:" syntax.yaml
expect_error type "type.yaml:2:11: geometry.length: 'two cm': not a number (expected number [cm]" type.yaml
expect_error range "range.yaml:2:11: geometry.length: '-2 cm' is out of range (expected in [0.0001, 100] cm)" range.yaml
expect_error unknown "unknown.yaml:2:3: geometry.lenght: unknown key (expected 'geometry.length'?)" unknown.yaml
expect_error unit "unit.yaml:2:11: geometry.length: '2 s': unit 's' is not a unit of this quantity" unit.yaml
expect_error stride "stride.yaml:2:12: fibers.count_x: 8 fibers do not fill whole 3D elements" stride.yaml
expect_error set_unknown "--set:1:1: geometry.lenght: unknown key" good.yaml --set geometry.lenght=3
expect_error set_value "--set:1:17: geometry.length: 'x': not a number" good.yaml --set geometry.length=x
expect_error missing_file "nope.yaml: cannot open the scenario file" nope.yaml
expect_error no_scenario "no scenario given" --dry-run
expect_error bad_option "command line:" good.yaml --frobnicate

# Errors are reported once, on 2 ranks too, with exit status 2.
rm -rf out
err=$(mpirun --oversubscribe -n 2 "$bin" range.yaml --output out 2>&1 >/dev/null)
status=$?
if [ $status -ne 2 ] || [ "$(grep -c '^error:' <<<"$err")" -ne 1 ] || [ -e out ]; then
  echo "FAIL mpi: exit $status, '$err'"; failures=$((failures + 1))
else
  echo "ok   mpi: one message, exit 2"
fi

# --dry-run validates, prints the plan and writes nothing; --ranks sizes a job elsewhere.
rm -rf out
plan=$("$bin" good.yaml --dry-run --output out)
status=$?
if [ $status -ne 0 ] || [ -e out ] || [[ "$plan" != *"decomposition"* ]] || [[ "$plan" != *"memory"* ]]; then
  echo "FAIL dry-run: exit $status, '$plan'"; failures=$((failures + 1))
else
  echo "ok   dry-run"
fi
plan=$("$bin" good.yaml --dry-run --ranks 4 --set parallel.ranks_per_node=2)
if [[ "$plan" != *"ranks        4"* ]]; then echo "FAIL dry-run --ranks: '$plan'"; failures=$((failures + 1)); else echo "ok   dry-run --ranks"; fi
plan=$("$bin" "$src/inputs/biceps_paper.yaml" --dry-run --ranks 27744)
if [[ "$plan" != *"decomposition 34 x 34 x 24"* ]]; then echo "FAIL paper sizing: '$plan'"; failures=$((failures + 1)); else echo "ok   paper's 27,744 ranks: 34 x 34 x 24"; fi
expect_error dry_run_too_many "parallel:" good.yaml --dry-run --ranks 100000

# --help and --version.
"$bin" --help | grep -q -- "--set" || { echo "FAIL --help"; failures=$((failures + 1)); }
"$bin" --version | grep -q "^muscle-emg [0-9]" || { echo "FAIL --version"; failures=$((failures + 1)); }

[ $failures -eq 0 ] && echo "all CLI checks passed"
exit $((failures > 0))
