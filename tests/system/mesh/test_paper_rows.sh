#!/usr/bin/env bash
# test_paper_rows.sh BINARY SOURCE_DIR: every scenario of inputs/paper/ sizes as the paper's
# Table 1 (Maier et al. 2019) by --dry-run --ranks N, without any mesh file: fibers, nodes per
# fiber and the decomposition. The table below is copied from the paper, not from the files.
set -euo pipefail
bin=$1 src=$2
table="7 4 2x2x1
13 18 3x3x2
25 64 4x4x4
37 150 5x5x6
67 448 7x8x8
109 1200 10x10x12
187 3468 17x17x12
277 7776 18x18x24
427 17496 27x27x24
523 27744 34x34x24"
files=("$src"/inputs/paper/row*.yaml)
[ "${#files[@]}" -eq 10 ] || { echo "expected 10 scenarios in inputs/paper, found ${#files[@]}"; exit 1; }
while read -r fibers ranks decomposition; do
  file=$(ls "$src"/inputs/paper/row*_$((fibers * fibers))_fibers.yaml)
  start=${EPOCHREALTIME//[!0-9]/}
  # A hang guard only (no timing assertion): the dry-run plans 27,744 ranks in well under a second.
  out=$(cd "$src" && timeout 120 "$bin" "$file" --dry-run --ranks "$ranks")
  us=$((${EPOCHREALTIME//[!0-9]/} - start))  # bash's clock in microseconds: no bc (not in a bare Debian)
  seconds=$(printf '%d.%03d' $((us / 1000000)) $((us / 1000 % 1000)))
  want="decomposition ${decomposition//x/ x } "
  grep -q "^$want" <<<"$out" || { echo "$file on $ranks ranks: expected '$want'"; echo "$out"; exit 1; }
  grep -q "^fibers *$fibers x $fibers = $((fibers * fibers)) fibers of 1480 nodes" <<<"$out" ||
    { echo "$file: wrong fiber grid"; echo "$out"; exit 1; }
  grep -q "^ranks *$ranks$" <<<"$out" || { echo "$file: wrong rank count"; echo "$out"; exit 1; }
  echo "$((fibers * fibers)) fibers on $ranks ranks: $decomposition (dry-run ${seconds} s)"
done <<<"$table"
