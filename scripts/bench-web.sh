#!/usr/bin/env bash
# The page's speed goals in headless Chromium: builds the release bundle, runs the e2e (which
# records every timing in target/e2e/timings.json, the design map over 3 fresh pages) and prints
# each figure beside its goal (tests/e2e/goals.json); exits 1 if a goal is not met. Not part of
# the test command: a slower machine is not a failure there. Record the figures, with the
# machine, in docs/PERFORMANCE.md.
#   bash scripts/bench-web.sh          build, run, compare
#   bash scripts/bench-web.sh --last   compare the last run's figures only
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" != "--last" ]; then
  bash scripts/setup.sh
  source scripts/env.sh
  trunk build --release
  TANDEM_MAP_RUNS=3 node tests/e2e/e2e.mjs dist || echo "bench-web: the e2e failed (above); its figures follow"
fi
node tests/e2e/goals.mjs target/e2e/timings.json
