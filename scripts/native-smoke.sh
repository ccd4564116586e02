#!/usr/bin/env bash
# The native app opens a window and keeps running: `tandem` without a subcommand (opening a
# link, as `--link` does) under Xvfb for 10 s must still be running (timeout's 124) and print
# no panic.
#   bash scripts/native-smoke.sh target/debug/tandem
set -uo pipefail
binary=${1:-target/debug/tandem}
log=$(mktemp)
xvfb-run -a -s "-screen 0 1280x800x24" timeout 10 "$binary" \
  --link 'http://127.0.0.1:8080/#v=1&preset=tn3849&omega=20&wf=100&kf=6.2&kr=6.2&g=0.1&case=II&method=full&mode=2&fu=hertz&su=rpm' \
  >"$log" 2>&1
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
