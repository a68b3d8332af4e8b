#!/usr/bin/env bash
# Golden files of the goal language: each tests/golden/dsl/NAME.goals parses to NAME.canonical
# and NAME.json, or fails with exactly NAME.err and exit status 2; canonical text is a fixpoint.
# Usage: golden_dsl.sh SELFSIM_BINARY REPO_ROOT
set -uo pipefail
binary=$1
cd "$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
cases=0
errors=0
fail() {
  echo "FAIL $1: $2"
  failures=$((failures + 1))
}
for input in tests/golden/dsl/*.goals; do
  name=$(basename "$input" .goals)
  base=${input%.goals}
  cases=$((cases + 1))
  status=0
  "$binary" parse "$input" >"$tmp/out" 2>"$tmp/err" || status=$?
  if [ -f "$base.err" ]; then
    errors=$((errors + 1))
    { [ -f "$base.canonical" ] || [ -f "$base.json" ]; } && fail "$name" "has both NAME.err and output"
    [ "$status" -eq 2 ] || fail "$name" "exit status $status, expected 2"
    [ -s "$tmp/out" ] && fail "$name" "printed to stdout although the input is bad"
    if ! cmp -s "$tmp/err" "$base.err"; then
      fail "$name" "diagnostic differs (expected, then actual)"
      diff "$base.err" "$tmp/err" | head -20
    fi
    continue
  fi
  if [ ! -f "$base.canonical" ] || [ ! -f "$base.json" ]; then
    fail "$name" "neither NAME.err nor both NAME.canonical and NAME.json"
    continue
  fi
  [ "$status" -eq 0 ] || fail "$name" "exit status $status, expected 0: $(head -1 "$tmp/err")"
  [ -s "$tmp/err" ] && fail "$name" "wrote to stderr: $(head -1 "$tmp/err")"
  if ! cmp -s "$tmp/out" "$base.canonical"; then
    fail "$name" "canonical form differs (expected, then actual)"
    diff "$base.canonical" "$tmp/out" | head -20
  fi
  "$binary" parse --json "$input" >"$tmp/json" 2>&1
  if ! cmp -s "$tmp/json" "$base.json"; then
    fail "$name" "JSON differs (expected, then actual)"
    diff "$base.json" "$tmp/json" | head -20
  fi
  # The canonical text parses back to itself.
  cp "$base.canonical" "$tmp/again.goals"
  "$binary" parse "$tmp/again.goals" >"$tmp/again" 2>&1
  cmp -s "$tmp/again" "$base.canonical" || fail "$name" "canonical form is not a fixpoint"
done
[ "$cases" -ge 40 ] || fail "suite" "only $cases cases, at least 40 wanted"
[ "$errors" -ge 15 ] || fail "suite" "only $errors error cases, at least 15 wanted"
echo "golden_dsl: $cases cases ($errors errors), $failures failures"
[ "$failures" -eq 0 ]
