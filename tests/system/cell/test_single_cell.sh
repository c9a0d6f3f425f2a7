#!/usr/bin/env bash
# test_single_cell.sh BINARY SOURCE_DIR WORK_DIR: `--single-cell` runs the scenario's cell model
# on one cell; its Heun trace (fiber.dt_0d) must match CVODE (cell.integrator: cvode, rtol 1e-10)
# of the same right-hand side: Vm within 0.5 mV at every sample, the peak within 0.2 mV and
# 0.01 ms (check_single_cell.py). Also: cell.csv's header, the plot, and located errors.
set -uo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
cat > cell.yaml <<'YAML'
simulation: {end_time: 15 ms}
fiber:
  stimuli:
    - {times: [1.2 ms], amplitude: 20 uA/cm^2, duration: 0.6 ms}
YAML
"$bin" cell.yaml --single-cell --output heun > heun.log 2>&1 || { cat heun.log; fail "heun run"; }
"$bin" cell.yaml --single-cell --output cvode --set cell.integrator=cvode --set cell.rtol=1e-10 \
  --set cell.atol=1e-10 > cvode.log 2>&1 || { cat cvode.log; fail "cvode run"; }
cat heun.log cvode.log
head -1 heun/cell.csv | grep -qx "t,membrane/V,sodium_channel_m_gate/m,sodium_channel_h_gate/h,potassium_channel_n_gate/n" ||
  fail "cell.csv header: $(head -1 heun/cell.csv)"
/usr/bin/python3 "$src/tests/system/cell/check_single_cell.py" heun/cell.csv cvode/cell.csv || fail "heun vs cvode"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  [ -s heun/cell.png ] || fail "no heun/cell.png"
fi
# Errors: located, exit 2, nothing written.
check_error() {  # NAME EXPECTED ARGS...
  local name=$1 expected=$2
  shift 2
  local out status
  out=$("$bin" cell.yaml "$@" 2>&1)
  status=$?
  if [ $status -ne 2 ] || [[ "$out" != *"$expected"* ]]; then fail "$name: exit $status: $out"; else echo "ok   $name"; fi
}
# CVODE cells on a small fiber run.
"$bin" cell.yaml --set cell.integrator=cvode --set simulation.end_time=1 --set fibers.count_x=1 \
  --set fibers.count_y=1 --set fibers.elements=30 --set output.volume=false --output fibers > fibers.log 2>&1 &&
  [ -s fibers/fibers.h5 ] && echo "ok   cvode cells on a fiber" || fail "cvode fiber run: $(tail -3 fibers.log)"
check_error "unknown model" "cell.model: 'shorten' is not a built-in cell model (expected one of: hodgkin_huxley_1952" \
  --set cell.model=shorten --single-cell --output bad
echo '<model/>' > mine.cellml
check_error "not a CellML file" "mine.cellml:1: model: not a CellML model" \
  --set cell.model=mine.cellml --single-cell --output bad
# A user's own CellML file (PMR's HH as published, its g_Na lowered by the file, not a key): it
# is generated and compiled into a plugin in the cache on the first run, loaded from it on the
# second (no compiler runs: the library is not rewritten), and equals the shipped
# hodgkin_huxley_1952_pmr kernel (the same file, g_Na set by cell.parameters) within 1e-9 mV:
# the plugin is one translation unit with the kernel flags, the shipped rhs is built without
# them, so the rest state found by Newton may differ in its last bits.
export MUSCLE_EMG_CACHE=$PWD/cache
sed 's|initial_value="120" name="g_Na"|initial_value="100" name="g_Na"|' \
  "$src/inputs/models/hodgkin_huxley_1952.cellml" > user_hh.cellml
grep -q 'initial_value="100" name="g_Na"' user_hh.cellml || fail "user_hh.cellml: the edit did not apply"
"$bin" cell.yaml --single-cell --output user1 --set cell.model=user_hh.cellml > user1.log 2>&1 ||
  { cat user1.log; fail "user CellML file, first run"; }
lib=$(find cache -name '*.so' | head -1)
[ -n "$lib" ] || fail "no plugin in the cache"
stamp=$(stat -c %Y.%s "$lib" 2>/dev/null)
"$bin" cell.yaml --single-cell --output user2 --set cell.model=user_hh.cellml > user2.log 2>&1 ||
  { cat user2.log; fail "user CellML file, second run"; }
[ "$(stat -c %Y.%s "$lib" 2>/dev/null)" = "$stamp" ] || fail "the second run rebuilt the plugin"
cmp -s user1/cell.csv user2/cell.csv || fail "the two runs of the user's file differ"
"$bin" cell.yaml --single-cell --output pmr --set cell.model=hodgkin_huxley_1952_pmr \
  --set "cell.parameters={sodium_channel/g_Na: 100 mS/cm^2}" > pmr.log 2>&1 || { cat pmr.log; fail "pmr run"; }
/usr/bin/python3 - user1/cell.csv pmr/cell.csv <<'PY' || fail "user file != shipped pmr kernel with g_Na 100"
import sys
import numpy as np
a, b = (np.genfromtxt(f, delimiter=",", skip_header=1) for f in sys.argv[1:3])
d = np.max(np.abs(a[:, 1] - b[:, 1])) if a.shape == b.shape else np.inf
print(f"user file vs shipped pmr kernel: {a.shape[0]} samples, max |dVm| {d:.3g} mV, peak {a[:, 1].max():.4f} mV")
sys.exit(0 if d < 1e-9 and a[:, 1].max() > 0 else 1)
PY
[ $failures -eq 0 ] && echo "ok   a user's CellML file: compiled once, loaded from the cache, equal to the shipped kernel"
check_error "unknown parameter" "cell.parameters.membrane/C: unknown parameter of the cell model (expected a parameter of hodgkin_huxley_1952; nearest: membrane/Cm" \
  --set "cell.parameters={membrane/C: 1}" --single-cell --output bad
[ ! -e bad ] || fail "a refused run wrote bad/"
exit $failures
