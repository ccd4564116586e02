#!/usr/bin/env bash
# Installs what building and testing Tandem needs, skipping what is already present.
# Idempotent: a second run only checks versions and takes about a second.
set -euo pipefail
cd "$(dirname "$0")/.."

toolchain=$(sed -n 's/^channel = "\(.*\)"/\1/p' rust-toolchain.toml)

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
