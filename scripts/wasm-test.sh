#!/usr/bin/env bash
# Run the suite under `wasm-pack test --node` and fail unless it really ran tests:
# a suite that compiles to zero tests (or skips them, as run_in_browser would) must not pass.
set -euo pipefail
cd "$(dirname "$0")/.."
log=$(mktemp)
trap 'rm -f "$log"' EXIT
wasm-pack test --node 2>&1 | tee "$log"
passed=$(grep -Eo 'test result: ok\. [0-9]+ passed' "$log" | awk '{s += $4} END {print s + 0}')
failed=$(grep -Eo '[0-9]+ failed' "$log" | awk '{s += $1} END {print s + 0}')
echo "wasm-pack test --node: $passed passed, $failed failed"
if [ "$passed" -lt 70 ]; then
  echo "error: expected at least 70 wasm tests to run, saw $passed (tests skipped or not compiled?)" >&2
  exit 1
fi
