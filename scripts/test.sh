#!/usr/bin/env bash
# Every check and test of Tandem, from a fresh clone: installs what is missing first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

step() { printf '\n== %s\n' "$*"; }

step "format"
cargo fmt --all -- --check
step "clippy (native, all targets)"
cargo clippy --locked --all-targets -- -D warnings
step "clippy (wasm32 library)"
cargo clippy --locked --lib --target wasm32-unknown-unknown -- -D warnings
step "build (wasm32 library)"
cargo build --locked --lib --target wasm32-unknown-unknown
step "tests"
log=$(mktemp)
cargo test --locked 2>&1 | tee "$log"
# One closing line over every test binary (cargo prints one per binary).
awk '/^test result:/ { p += $4; f += $6 } END { printf "\ntests: %d passed, %d failed\n", p, f }' "$log"
rm -f "$log"
