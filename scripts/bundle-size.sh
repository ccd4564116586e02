#!/usr/bin/env bash
# The web bundle's .wasm size against the budget: ≤ 4.0 MB raw, ≤ 1.40 MB gzip -9
# (1.28 MB after issue 18: the room left is what new features may spend).
#   bash scripts/bundle-size.sh dist
set -euo pipefail
wasm=$(ls "${1:-dist}"/*.wasm)
raw=$(stat -c %s "$wasm")
gz=$(gzip -9 -c "$wasm" | wc -c)
awk -v n="$(basename "$wasm")" -v r="$raw" -v g="$gz" \
  'BEGIN { printf "wasm: %s raw %.2f MB, gzip %.2f MB\n", n, r / 1e6, g / 1e6 }'
passed=0 failed=0
if [ "$raw" -le 4000000 ]; then passed=$((passed + 1)); else echo "FAIL raw size over 4.0 MB"; failed=$((failed + 1)); fi
if [ "$gz" -le 1400000 ]; then passed=$((passed + 1)); else echo "FAIL gzip size over 1.40 MB"; failed=$((failed + 1)); fi
echo "bundle: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
