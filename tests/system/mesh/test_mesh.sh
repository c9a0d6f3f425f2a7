#!/usr/bin/env bash
# test_mesh.sh BINARY SOURCE_DIR WORK
set -euo pipefail
bin=$1 src=$2 work=$3
here="$src/tests/system/mesh"
rm -rf "$work" && mkdir -p "$work"
run="$src/tests/support/mpirun.sh"
mesh() { /usr/bin/python3 "$src/scripts/make_mesh" "$@" >/dev/null; }
common="--fibers 7 --elements 48 --length 2cm --radius-max 3mm --radius-end 1mm --bend 2mm"

# 1. The built-in spindle and a make_mesh file of it: the same run (2 ranks).
mesh "$work/spindle.h5" $common
"$run" 2 "$bin" "$here/spindle.yaml" --output "$work/builtin" >/dev/null
"$run" 2 "$bin" "$here/spindle.yaml" --output "$work/file" --set geometry.shape=file \
  --set geometry.file="$work/spindle.h5" >/dev/null

# 2. Broken files: exit 2, a located message naming the file, no output directory.
for defect in nan crossing shape missing truncate; do
  mesh "$work/$defect.h5" $common --defect "$defect"
  set +e
  "$run" 2 "$bin" "$here/spindle.yaml" --output "$work/bad_$defect" --set geometry.shape=file \
    --set geometry.file="$work/$defect.h5" 2>"$work/$defect.err" >/dev/null
  status=$?
  set -e
  [ "$status" -eq 2 ] || { echo "defect $defect: exit $status, expected 2"; cat "$work/$defect.err"; exit 1; }
  grep -q "^error: --set:.*geometry.file: $work/$defect.h5: " "$work/$defect.err" ||
    { echo "defect $defect: no located message"; cat "$work/$defect.err"; exit 1; }
  [ ! -e "$work/bad_$defect" ] || { echo "defect $defect: output written"; exit 1; }
  # --dry-run runs the same check.
  set +e
  "$run" 1 "$bin" "$here/spindle.yaml" --dry-run --set geometry.shape=file --set geometry.file="$work/$defect.h5" \
    >/dev/null 2>&1
  status=$?
  set -e
  [ "$status" -eq 2 ] || { echo "defect $defect: --dry-run exit $status, expected 2"; exit 1; }
done

# 3. One fiber, and one row of seven, on 1 and 2 ranks (the fiber along the middle of one 3D
#    element across, a fat layer around).
for shape in "1 1" "1 7"; do
  set -- $shape
  for np in 1 2; do
    "$run" "$np" "$bin" "$here/spindle.yaml" --output "$work/single_$1x$2_np$np" --set geometry.shape=cuboid \
      --set geometry.width=1mm --set geometry.height=3mm --set fibers.count_x=$1 --set fibers.count_y=$2 \
      --set 'tissue.layers=[{name: fat, thickness: 1 mm}]' --set 'electrodes.needles=[{name: tip, position: [0 cm, 0 cm, 1.2 cm]}]' >/dev/null
  done
done
exec /usr/bin/python3 "$here/check_mesh.py" "$work"
