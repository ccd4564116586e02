#!/usr/bin/env bash
# Installs what building and testing Tandem needs, skipping what is already present:
# the pinned Rust toolchain with clippy, rustfmt and the wasm32 target; trunk and
# wasm-bindgen-cli (versions pinned, cargo install); wasm-opt (binaryen) and playwright-core
# from npm (web/package-lock.json); Debian's chromium, chromium-driver, xvfb and xauth.
# A second run only compares versions and takes about a second. Each install says how long it
# took. trunk and wasm-bindgen-cli are build tools: they are built without LTO and without TLS
# (trunk never downloads here: Trunk.toml's offline = true) at opt-level 0, which takes a
# fraction of their own release profiles' time (trunk's is fat LTO with one codegen unit):
# trunk only starts cargo, wasm-bindgen and wasm-opt (the same bundle, as fast), and
# wasm-bindgen at opt-level 0 rewrites the 6.3 MB module in about 2.3 s instead of 0.6 (the
# same bytes) and installs in a third of the CPU time of opt-level 1 (docs/PERFORMANCE.md).
#   bash scripts/setup.sh              everything
#   bash scripts/setup.sh --build      only what building the web bundle needs (no browser)
#   bash scripts/setup.sh --toolchain  only the Rust toolchain, its components and target
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-all}

toolchain=$(sed -n 's/^channel = "\(.*\)"/\1/p' rust-toolchain.toml)
trunk_version=0.21.14
# wasm-bindgen-cli must equal the wasm-bindgen crate in Cargo.lock.
wasm_bindgen_version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/[^0-9.]/, ""); print; exit }' Cargo.lock)

if ! rustup run "$toolchain" rustc --version >/dev/null 2>&1; then
  echo "setup: installing Rust $toolchain"
  rustup toolchain install "$toolchain" --profile minimal --component clippy,rustfmt
fi
for component in clippy rustfmt; do
  if ! rustup component list --toolchain "$toolchain" --installed | grep -q "^$component"; then
    echo "setup: adding $component"
    rustup component add --toolchain "$toolchain" "$component"
  fi
done
if ! rustup target list --toolchain "$toolchain" --installed | grep -qx wasm32-unknown-unknown; then
  echo "setup: adding the wasm32-unknown-unknown target"
  rustup target add --toolchain "$toolchain" wasm32-unknown-unknown
fi

# timed LABEL COMMAND…: runs the command and says how long it took.
timed() {
  local label=$1 start=$SECONDS
  shift
  "$@"
  echo "setup: $label took $((SECONDS - start)) s"
}
# A build tool's release profile, cheap to compile.
quick_build=(--config profile.release.lto=false --config profile.release.codegen-units=16
  --config profile.release.debug=0 --config profile.release.strip=true)

[ "$mode" = --toolchain ] && exit 0

cargo_bin="${CARGO_HOME:-$HOME/.cargo}/bin"
if [ "$("$cargo_bin/trunk" --version 2>/dev/null)" != "trunk $trunk_version" ]; then
  echo "setup: installing trunk $trunk_version (about 5 minutes)"
  # Without its default features: no TLS stack and no update check (never used offline).
  timed trunk cargo install trunk --version "$trunk_version" --locked --no-default-features \
    "${quick_build[@]}" --config profile.release.opt-level=0
fi
if [ "$("$cargo_bin/wasm-bindgen" --version 2>/dev/null)" != "wasm-bindgen $wasm_bindgen_version" ]; then
  echo "setup: installing wasm-bindgen-cli $wasm_bindgen_version (about 2 minutes)"
  # Not --locked: its own lock file pins a crate version the registry no longer has. No TLS:
  # its test runner talks plain HTTP to chromedriver on this machine.
  timed wasm-bindgen-cli cargo install wasm-bindgen-cli --version "$wasm_bindgen_version" \
    --no-default-features "${quick_build[@]}" --config profile.release.opt-level=0
fi

if [ ! -x web/node_modules/.bin/wasm-opt ] || [ ! -d web/node_modules/playwright-core ]; then
  echo "setup: installing web/package.json's tools (binaryen, playwright-core) from npm"
  (cd web && timed "npm ci" npm ci --no-audit --no-fund)
fi

if [ "$mode" = all ] && { ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null \
  || ! command -v xvfb-run >/dev/null || ! command -v xauth >/dev/null; }; then
  echo "setup: installing Debian's chromium, chromium-driver, xvfb and xauth"
  timed "apt-get update" apt-get update -qq
  timed "apt-get install" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -qq chromium chromium-driver xvfb xauth
fi
