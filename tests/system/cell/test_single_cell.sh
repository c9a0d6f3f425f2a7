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
check_error "a CellML file" "cell.model: 'mine.cellml': running a CellML file is not yet supported" \
  --set cell.model=mine.cellml --single-cell --output bad
check_error "unknown parameter" "cell.parameters.membrane/C: unknown parameter of the cell model (expected a parameter of hodgkin_huxley_1952; nearest: membrane/Cm" \
  --set "cell.parameters={membrane/C: 1}" --single-cell --output bad
[ ! -e bad ] || fail "a refused run wrote bad/"
exit $failures
