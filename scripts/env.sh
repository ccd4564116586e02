# Sourced by the scripts: puts the project's tools first on PATH.
# shellcheck shell=bash
export PATH="$PWD/web/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
