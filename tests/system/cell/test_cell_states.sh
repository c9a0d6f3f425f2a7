#!/usr/bin/env bash
# test_cell_states.sh BINARY SOURCE_DIR WORK_DIR: the cell model's states as outputs and in the
# checkpoint (check_cell_states.py reads the files):
# - output.states: [Vm, m] writes exactly those fields into fibers.h5 (the dry run says what
#   they and all the states cost); fiber.probes[].states: [h, Vm] writes /probes/0/h and Vm;
# - the checkpoint holds fiber_<state> for every state of the model and the record names the
#   model (name, source hash, CellML state names); a restart continues it bit for bit;
# - a checkpoint whose record names another model is refused, located at cell.model (exit 2);
#   one without the record (before cell models) is the built-in HH's and resumes;
# - output.states naming no state, and output.gates together with output.states: located errors.
set -uo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
py=/usr/bin/python3
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }
cat > states.yaml <<'YAML'
simulation: {end_time: 2 ms}
output: {interval: 0.5 ms, volume: false, states: [Vm, m]}
geometry: {length: 1 cm}
fibers: {count_x: 4, count_y: 4, elements: 51}
fiber:
  stimuli:
    - {times: [0 ms]}
  probes:
    - {i: 1, j: 1, position: 0.7, states: [h, Vm]}
checkpoint: {interval: 1 ms}
YAML
"$bin" states.yaml --dry-run > dry.txt 2>&1 || fail "dry run: $(cat dry.txt)"
grep -q "^fibers.h5    2 of the 4 states (Vm, m); all 4 would be" dry.txt && ok "dry run names the written states" ||
  fail "dry run: $(grep fibers.h5 dry.txt)"
grep -q "0D: 3328 (4 states per fiber node, cell model hodgkin_huxley_1952)" dry.txt || fail "dry run DOFs: $(grep DOFs dry.txt)"
"$bin" states.yaml --output full > full.log 2>&1 || fail "full run: $(tail -3 full.log)"
"$bin" states.yaml --output part --set simulation.end_time=1.2 > part.log 2>&1 || fail "part run: $(tail -3 part.log)"
cp -r part saved_part
"$bin" states.yaml --restart part > restart.log 2>&1 || fail "restart: $(tail -3 restart.log)"
$py "$src/tests/system/cell/check_cell_states.py" full part && ok "fields, probes, checkpoint, restart bitwise" ||
  fail "check_cell_states.py"
# Another model's checkpoint: refused before any output, located at cell.model.
for variant in other old; do
  rm -rf "$variant" && cp -r saved_part "$variant"
  $py "$src/tests/system/cell/check_cell_states.py" --edit-record "$variant/checkpoint.h5" "$variant"
  out=$("$bin" states.yaml --restart "$variant" 2>&1)
  status=$?
  if [ "$variant" = other ]; then
    if [ $status -eq 2 ] && [[ "$out" == *"cell.model: the checkpoint in other holds the states of the cell model hodgkin_huxley_1953"* ]] &&
      cmp -s other/fibers.h5 saved_part/fibers.h5; then
      ok "a checkpoint of another model is refused"
    else
      fail "another model's checkpoint: exit $status: $out"
    fi
  else
    # A pre-cell-model checkpoint (no record, fiber_Vm/m/h/n): the built-in HH resumes it.
    [ $status -eq 0 ] && ok "a checkpoint without the cell-model record resumes with HH" ||
      fail "old checkpoint: exit $status: $out"
  fi
done
check_error() {  # NAME EXPECTED ARGS...
  local name=$1 expected=$2
  shift 2
  local out status
  out=$("$bin" states.yaml --dry-run "$@" 2>&1)
  status=$?
  if [ $status -ne 2 ] || [[ "$out" != *"$expected"* ]]; then fail "$name: exit $status: $out"; else ok "$name"; fi
}
check_error "unknown output state" "error: --set:1:15: output.states: 'mm' is not a state of the cell model hodgkin_huxley_1952 (expected Vm, all, or state names; nearest: sodium_channel_m_gate/m" \
  --set "output.states=[Vm, mm]"
check_error "gates and states" "output.gates: given together with output.states" --set output.gates=true
check_error "unknown probe state" "fiber.probes[0].states: 'Vx' is not a state" --set "fiber.probes[0].states=[Vx]"
exit $failures
