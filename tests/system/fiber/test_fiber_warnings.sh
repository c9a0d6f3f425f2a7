#!/usr/bin/env bash
# test_fiber_warnings.sh BINARY SOURCE_DIR WORK_DIR: saying when nothing happens, on 1 and 2 ranks.
# - the default fiber stimulus fires every fiber: no warning;
# - a stimulus below threshold: a warning before the run (also --dry-run) naming the key and the
#   threshold, and one after it that no fiber fired;
# - 37 degC: the heat-block warning before and after, naming cell.temperature (exit 0);
# - no stimuli at all: the warning after the run says nothing stimulates the fibers.
set -uo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
failures=0
cat > fibers.yaml <<'YAML'
simulation: {end_time: 4 ms}
output: {interval: 1 ms, volume: false}
geometry: {length: 1 cm}
fibers: {count_x: 4, count_y: 4, elements: 99}
fiber:
  stimuli:
    - {times: [0 ms]}
YAML
printf 'simulation: {end_time: 1 ms}\noutput: {interval: 1 ms, volume: false}\nfibers: {count_x: 4, count_y: 4}\n' > none.yaml

check() {  # NAME EXPECTED-SUBSTRINGS(|-separated, "" = no warning) COMMAND...
  local name=$1 expected=$2
  shift 2
  local out status
  out=$("$@" 2>&1)
  status=$?
  local ok=1
  [ $status -eq 0 ] || ok=0
  if [ -z "$expected" ]; then
    [[ "$out" != *"warning:"* ]] || ok=0
  else
    IFS='|' read -ra parts <<<"$expected"
    for p in "${parts[@]}"; do [[ "$out" == *"$p"* ]] || ok=0; done
  fi
  if [ $ok -eq 1 ]; then
    echo "ok   $name"
  else
    echo "FAIL $name: exit $status: $out"
    failures=$((failures + 1))
  fi
}

for np in 1 2; do
  run=("$src/tests/support/mpirun.sh" "$np" "$bin")
  check "np$np defaults fire" "" "${run[@]}" fibers.yaml --output "d$np"
  check "np$np weak stimulus" "warning: fiber.stimuli[0]: 100 uA/cm^2|threshold here is about 15|warning: no fiber fired" \
    "${run[@]}" fibers.yaml --set "fiber.stimuli[0].amplitude=100" --output "w$np"
  check "np$np heat block" "warning: cell.temperature: 37 degC|heat block|fire up to about 3|warning: no fiber fired" \
    "${run[@]}" fibers.yaml --set cell.temperature=37 --output "h$np"
  check "np$np no stimuli" "warning: no fiber fired|nothing stimulates them" "${run[@]}" none.yaml --output "n$np"
done
check "dry-run weak stimulus" "warning: fiber.stimuli[0]: 100 uA/cm^2" "$bin" fibers.yaml --dry-run \
  --set "fiber.stimuli[0].amplitude=100"
exit $failures
