#!/usr/bin/env bash
# test_docs_reference.sh BINARY DOCS: docs/scenario.md carries exactly the key table that the
# declarations produce (between its BEGIN/END markers). Regenerate with scripts/update-docs.
set -euo pipefail
bin=$1 docs=$2
expected=$("$bin" --scenario-reference)
actual=$(sed -n '/<!-- BEGIN KEYS/,/<!-- END KEYS/p' "$docs" | sed '1d;$d')
if [ "$expected" != "$actual" ]; then
  echo "docs/scenario.md is out of date with the declared keys; run scripts/update-docs. Difference:"
  diff <(echo "$expected") <(echo "$actual") || true
  exit 1
fi
echo "docs/scenario.md lists all $(grep -c '^| `' <<<"$expected") declared keys"
