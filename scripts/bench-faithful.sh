#!/usr/bin/env bash
# The paper's planners against the version before the vehicle work:
# criterion's `plan` group (traditional and improved on S1-S6) is measured at BASE (default
# a55fd0e, the last commit before the vehicle) and saved as the baseline `before`, then at the
# working tree and compared with it; criterion prints each benchmark's change.
#   scripts/bench-faithful.sh            (make bench-faithful; about 4 minutes, a quiet machine)
set -euo pipefail
cd "$(dirname "$0")/.."
base="${BASE:-a55fd0e}"
work="$PWD/target/bench-base"
export CRITERION_HOME="$PWD/target/criterion-faithful"
if [ ! -d "$work" ]; then git worktree add --force --detach "$work" "$base" >/dev/null; fi
git -C "$work" checkout --quiet --detach "$base"
opts=(--warm-up-time 1 --measurement-time 3 --noplot)
(cd "$work" && CARGO_TARGET_DIR="$PWD/../bench-base-target" cargo bench --bench planner -- '^plan/' --save-baseline before "${opts[@]}") > /dev/null
cargo bench --bench planner -- '^plan/' --baseline before "${opts[@]}"
