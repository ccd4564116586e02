#!/usr/bin/env bash
# The main job: builds the web app's release bundle offline and serves it at
# http://127.0.0.1:8080 (Ctrl-C stops). `cargo run --release` opens the same app in a window;
# `tandem <subcommand>` is the command-line tool (README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --build
source scripts/env.sh
trunk build --release
echo "Tandem: http://127.0.0.1:8080"
exec python3 -m http.server --bind 127.0.0.1 8080 --directory dist
