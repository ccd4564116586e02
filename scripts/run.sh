#!/usr/bin/env bash
# The main job: builds Tandem and prints the natural modes of the NACA TN 3849 helicopter.
# Extra arguments go to `tandem modes` (e.g. --omega 20 --format json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo run --locked --release --quiet -- modes "$@"
