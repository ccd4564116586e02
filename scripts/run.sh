#!/usr/bin/env bash
# The main job: builds the web app's release bundle offline and serves it at
# http://127.0.0.1:8080 (Ctrl-C stops). `cargo run --release` opens the same app in a window;
# `tandem <subcommand>` is the command-line tool (README).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
bash scripts/setup.sh --toolchain
source scripts/env.sh
# The bundle's cargo build runs beside the installs of trunk and wasm-bindgen-cli: its
# link-time optimization keeps one core busy for minutes, and they use the other. trunk then
# finds it built. Its output is in target/run-cargo.log (trunk repeats any error).
mkdir -p target
cargo build --locked --profile wasm-release --target wasm32-unknown-unknown --bin tandem \
  >target/run-cargo.log 2>&1 &
build=$!
bash scripts/setup.sh --build
wait "$build" || echo "run: the bundle's cargo build failed (target/run-cargo.log); trunk tries again"
trunk build --release
bash scripts/bundle-size.sh dist || true
echo "run: built in $((SECONDS - start)) s"
echo "Tandem: http://127.0.0.1:8080"
exec python3 -m http.server --bind 127.0.0.1 8080 --directory dist
