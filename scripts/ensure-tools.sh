#!/usr/bin/env bash
# Install what the build and the tests need, when it is missing. Safe to run repeatedly.
#   scripts/ensure-tools.sh build    Rust wasm target, wasm-pack, npm packages (wasm-opt, server)
#   scripts/ensure-tools.sh browser  the above plus Debian's Chromium for the browser suite
set -euo pipefail
cd "$(dirname "$0")/.."
want=${1:-build}

if ! rustup target list --installed 2>/dev/null | grep -q '^wasm32-unknown-unknown$'; then
  echo "==> rustup target add wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi
if ! command -v wasm-pack >/dev/null 2>&1; then
  echo "==> cargo install --locked wasm-pack (about 2 minutes, once)"
  cargo install --locked wasm-pack
fi
if [ ! -x node_modules/.bin/wasm-opt ] || [ ! -d node_modules/playwright-core ] || [ ! -x node_modules/.bin/http-server ] || [ ! -f node_modules/axe-core/axe.min.js ] || [ ! -x node_modules/.bin/tsc ]; then
  echo "==> npm ci (wasm-opt from binaryen, playwright-core, http-server, axe-core, typescript)"
  npm ci --no-audit --no-fund
fi
if [ "$want" = browser ] && [ ! -x /usr/bin/chromium ]; then
  echo "==> apt-get install chromium (headless browser for the page tests)"
  if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium >/dev/null
fi
