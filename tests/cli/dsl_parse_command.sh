#!/usr/bin/env bash
# `selfsim parse` end to end: help, version, --goals, --json, and every way a file can be bad.
# Usage: dsl_parse_command.sh SELFSIM_BINARY REPO_ROOT
set -uo pipefail
binary=$1
cd "$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
game=examples/competitive_game/game.goals

# expect NAME STATUS STDOUT_PATTERN STDERR_PATTERN -- ARGS...: runs selfsim with ARGS; an empty
# pattern checks nothing.
expect() {
  local name=$1 want=$2 out_pattern=$3 err_pattern=$4
  shift 5
  local status=0
  "$binary" "$@" >"$tmp/out" 2>"$tmp/err" || status=$?
  if [ "$status" -ne "$want" ]; then
    echo "FAIL $name: exit status $status, expected $want"; failures=$((failures + 1)); return
  fi
  if [ -n "$out_pattern" ] && ! grep -qE -- "$out_pattern" "$tmp/out"; then
    echo "FAIL $name: stdout lacks /$out_pattern/:"; head -5 "$tmp/out"; failures=$((failures + 1))
  fi
  if [ -n "$err_pattern" ] && ! grep -qE -- "$err_pattern" "$tmp/err"; then
    echo "FAIL $name: stderr lacks /$err_pattern/:"; head -5 "$tmp/err"; failures=$((failures + 1))
  fi
  if [ "$want" -eq 0 ] && [ -s "$tmp/err" ]; then
    echo "FAIL $name: wrote to stderr although it succeeded"; failures=$((failures + 1))
  fi
  if [ "$want" -eq 2 ] && [ -s "$tmp/out" ]; then
    echo "FAIL $name: printed to stdout although it failed"; failures=$((failures + 1))
  fi
}

expect help 0 'parse' '' -- --help
expect version 0 '^selfsim [0-9]+\.[0-9]+\.[0-9]+' '' -- --version
expect parse_help 0 '--json' '' -- parse --help
expect parse_help_goals 0 '--goals' '' -- parse --help
expect whole_file 0 '^goals open \{' '' -- parse "$game"
expect one_set 0 '^goals hide \{' '' -- parse "$game" --goals hide
expect one_set_json 0 '"name": "decoy"' '' -- parse --json --goals decoy "$game"
expect unknown_set 2 '' "^$game: error: no goal set \`hid\` in the file; did you mean \`hide\`\?$" \
  -- parse "$game" --goals hid
expect unknown_set_far 2 '' "no goal set \`zzzzzz\` in the file$" -- parse "$game" --goals zzzzzz
expect missing_file 2 '' '^no/such.goals: error: cannot read the goal file: no such file$' \
  -- parse no/such.goals
expect directory 2 '' '^examples: error: cannot read the goal file: it is a directory$' \
  -- parse examples
expect no_file_argument 2 '' 'FILE' -- parse
expect unknown_option 2 '' '--jsn' -- parse "$game" --jsn

# --goals output is exactly that set's part of the whole canonical form.
"$binary" parse "$game" >"$tmp/all"
"$binary" parse "$game" --goals hide >"$tmp/hide"
grep -q -F -x -f "$tmp/hide" "$tmp/all" || { echo "FAIL one_set: not part of the whole"; failures=$((failures + 1)); }
[ "$(wc -l <"$tmp/hide")" -eq 4 ] || { echo "FAIL one_set: expected 4 lines"; failures=$((failures + 1)); }

# The JSON is well formed and the --goals JSON holds just one set.
if command -v python3 >/dev/null; then
  "$binary" parse --json --goals open "$game" |
    python3 -c 'import json,sys; d=json.load(sys.stdin); assert [s["name"] for s in d["goal_sets"]]==["open"]' ||
    { echo "FAIL one_set_json: not one goal set"; failures=$((failures + 1)); }
fi

# Output that cannot be written is a failure (exit 1), not a success.
if [ -w /dev/full ]; then
  status=0
  "$binary" parse examples/competitive_game/game.goals >/dev/full 2>/dev/null || status=$?
  if [ "$status" -ne 1 ]; then
    echo "FAIL full_output: exit $status, expected 1"; failures=$((failures + 1))
  fi
fi

echo "dsl_parse_command: $failures failures"
[ "$failures" -eq 0 ]
