#!/usr/bin/env bash
# Re-approves the goal-language golden files after an intended change: rewrites each case's
# expected output from what `selfsim parse` prints now. Review `git diff tests/golden/dsl` after.
# Usage: scripts/approve-golden.sh [SELFSIM_BINARY]   (default build/selfsim)
set -euo pipefail
cd "$(dirname "$0")/.."
binary=${1:-build/selfsim}
if [ ! -x "$binary" ]; then
  echo "approve-golden: no $binary; build first (scripts/build.sh)" >&2
  exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for input in tests/golden/dsl/*.goals; do
  base=${input%.goals}
  status=0
  "$binary" parse "$input" >"$tmp/out" 2>"$tmp/err" || status=$?
  if [ "$status" -eq 0 ]; then
    mv "$tmp/out" "$base.canonical"
    "$binary" parse --json "$input" >"$base.json"
    rm -f "$base.err"
  elif [ "$status" -eq 2 ]; then
    mv "$tmp/err" "$base.err"
    rm -f "$base.canonical" "$base.json"
  else
    echo "approve-golden: $input: exit status $status (a crash?); nothing approved for it" >&2
    exit 1
  fi
done
git --no-pager diff --stat -- tests/golden/dsl || true
git --no-pager status --short -- tests/golden/dsl || true
