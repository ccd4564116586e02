#!/usr/bin/env bash
# The native app opens a window and keeps running: `tandem` without a subcommand under Xvfb
# for 10 s must still be running (timeout's 124) and print no panic.
#   bash scripts/native-smoke.sh target/debug/tandem
set -uo pipefail
binary=${1:-target/debug/tandem}
log=$(mktemp)
xvfb-run -a -s "-screen 0 1280x800x24" timeout 10 "$binary" >"$log" 2>&1
status=$?
if [ "$status" -eq 124 ] && ! grep -q panicked "$log"; then
  echo "native window stayed up for 10 s"
  echo "native: 1 passed, 0 failed"
  rm -f "$log"
else
  echo "FAIL native window: exit $status"
  cat "$log"
  echo "native: 0 passed, 1 failed"
  rm -f "$log"
  exit 1
fi
