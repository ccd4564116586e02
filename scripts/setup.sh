#!/usr/bin/env bash
# Installs what building and testing Tandem needs, skipping what is already present:
# the pinned Rust toolchain with clippy, rustfmt and the wasm32 target; trunk and
# wasm-bindgen-cli (versions pinned, cargo install); wasm-opt (binaryen) and playwright-core
# from npm (web/package-lock.json); Debian's chromium, chromium-driver, xvfb and xauth.
# A second run only compares versions and takes about a second.
#   bash scripts/setup.sh          everything
#   bash scripts/setup.sh --build  only what building the web bundle needs (no browser)
set -euo pipefail
cd "$(dirname "$0")/.."
need_browser=1
[ "${1:-}" = "--build" ] && need_browser=0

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

cargo_bin="${CARGO_HOME:-$HOME/.cargo}/bin"
if [ "$("$cargo_bin/trunk" --version 2>/dev/null)" != "trunk $trunk_version" ]; then
  echo "setup: installing trunk $trunk_version (about 7 minutes)"
  cargo install trunk --version "$trunk_version" --locked
fi
if [ "$("$cargo_bin/wasm-bindgen" --version 2>/dev/null)" != "wasm-bindgen $wasm_bindgen_version" ]; then
  echo "setup: installing wasm-bindgen-cli $wasm_bindgen_version (about 3 minutes)"
  # Not --locked: its own lock file pins a crate version the registry no longer has.
  cargo install wasm-bindgen-cli --version "$wasm_bindgen_version"
fi

if [ ! -x web/node_modules/.bin/wasm-opt ] || [ ! -d web/node_modules/playwright-core ]; then
  echo "setup: installing web/package.json's tools (binaryen, playwright-core) from npm"
  (cd web && npm ci --no-audit --no-fund)
fi

if [ "$need_browser" = 1 ] && { ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null \
  || ! command -v xvfb-run >/dev/null || ! command -v xauth >/dev/null; }; then
  echo "setup: installing Debian's chromium, chromium-driver, xvfb and xauth"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver xvfb xauth
fi
