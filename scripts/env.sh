# Sourced by the scripts: tool locations and settings shared by setup, serve and check.
# shellcheck shell=bash
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ROOT
# npm's wasm-opt (binaryen 132) must come before any system one (Debian's 108 breaks the wasm),
# and the Node.js that scripts/setup installs from npm, when the machine's is older than
# playwright-core needs (Debian 12's is 18), before the machine's.
NODE_PACKAGE="node-linux-$(uname -m | sed 's/x86_64/x64/; s/aarch64/arm64/')"
NODE_DIR="$ROOT/.tools/node/node_modules/$NODE_PACKAGE/bin"
export PATH="$ROOT/node_modules/.bin:$NODE_DIR:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
# Trunk must not try to reach the internet (only package registries are reachable here).
export TRUNK_SKIP_VERSION_CHECK=true
export CHROMEDRIVER="${CHROMEDRIVER:-/usr/bin/chromedriver}"
export CHROMIUM="${CHROMIUM:-/usr/bin/chromium}"
TRUNK_VERSION="0.21.14"
# playwright-core 1.66 needs Node.js 20 or later; this one is on the npm registry as a package.
NODE_VERSION="20.20.2"

# The wasm-bindgen version Cargo.lock resolved: the CLI must match it exactly.
wasm_bindgen_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' "$ROOT/Cargo.lock"
}

log() { printf '\033[1m==> %s\033[0m\n' "$*"; }
