#!/usr/bin/env bash
# test_fiber_errors.sh BINARY SOURCE_DIR WORK_DIR: the fiber solve's failures end to end.
# - time steps that do not divide: "error: FILE:LINE:COL: fiber.dt_0d: ..." and exit 2;
# - a blow-up (steps far too large for Heun): exit 1, a message naming the time, the fiber
#   (i, j), the node and the hint, and probes.h5 written up to it.
set -uo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
failures=0
small=(--set simulation.end_time=3 --set output.volume=false --set fibers.count_x=4 --set fibers.count_y=4
  --set "fiber.probes=[{i: 1, j: 1, position: 0.5}]")

printf 'fiber:\n  dt_splitting: 3 us\n  dt_0d: 1 us\n' > steps.yaml
err=$("$bin" steps.yaml --output out 2>&1 >/dev/null)
status=$?
if [ $status -ne 2 ] || [[ "$err" != *"steps.yaml:3:"*"fiber.dt_0d"*"1.5 us"* ]] || [ -e out ]; then
  echo "FAIL steps: exit $status: $err"; failures=$((failures + 1))
else
  echo "ok   steps: $err"
fi

err=$("$bin" "$src/inputs/demo.yaml" "${small[@]}" --set fiber.dt_0d=0.25ms --set fiber.dt_1d=0.5ms \
  --set fiber.dt_splitting=0.5ms --output blowup 2>&1 >/dev/null)
status=$?
if [ $status -ne 1 ] || [[ "$err" != *"blow-up at t = "*"fiber (i, j) = ("*"node k = "*"reduce fiber.dt_0d"* ]]; then
  echo "FAIL blow-up: exit $status: $err"; failures=$((failures + 1))
elif [ ! -s blowup/probes.h5 ]; then
  echo "FAIL blow-up: no probes.h5 written"; failures=$((failures + 1))
else
  echo "ok   blow-up: $err"
fi
exit $failures
