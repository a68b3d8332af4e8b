#!/usr/bin/env bash
# Every command refuses a file it cannot read with one message naming it and exit status 2:
# a directory, a device that never ends (/dev/zero) and a pipe with no writer (reading either
# would hang), for each kind of input file. `timeout` turns a hang into a failure. /dev/null
# alone reads as an empty file.
set -euo pipefail
selfsim=$1
cd "$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkfifo "$work/pipe.json"
ln -s /dev/zero "$work/zero.json"
game=examples/competitive_game
fb=examples/false_belief
failures=0
expect() {  # expect EXPECTED_STDERR_LINE ARGS...
  local expected=$1; shift
  set +e
  timeout 20 "$selfsim" "$@" >"$work/out" 2>"$work/err"
  local status=$?
  set -e
  if [ "$status" != 2 ] || [ -s "$work/out" ] || [ "$(cat "$work/err")" != "$expected" ]; then
    echo "FAIL: selfsim $*: exit $status (expected 2)"
    echo "  expected stderr: $expected"
    echo "  got stderr:      $(cat "$work/err")"
    echo "  stdout:          $(head -c 300 "$work/out")"
    failures=$((failures + 1))
  fi
}
for bad in /dev/zero "$work/zero.json" "$work/pipe.json"; do
  expect "$bad: error: cannot read the goal file: it is not a regular file" parse "$bad"
  expect "$bad: error: cannot read the scene file: it is not a regular file" check "$bad"
  expect "$bad: error: cannot read the goal file: it is not a regular file" \
    check $game/scene.json "$bad"
  expect "$bad: error: cannot read the scene file: it is not a regular file" see "$bad"
  expect "$bad: error: cannot read the event script: it is not a regular file" \
    replay $fb/scene.json "$bad"
done
for bad in "$work/zero.json" "$work/pipe.json"; do
  expect "$bad: error: cannot read the behaviour tree file: it is not a regular file" \
    simulate $game/scene.json "$bad"
done
expect "$work: error: cannot read the scene file: it is a directory" check "$work"
expect "$work: error: cannot read the event script: it is a directory" replay $fb/scene.json "$work"
# /dev/null is the one device read, as an empty file: a script of no events, questions by --ask.
answer=$(timeout 20 "$selfsim" replay $fb/scene.json /dev/null --ask "where is marble") \
  || { echo "FAIL: replay /dev/null exited $?"; failures=$((failures + 1)); }
[ "$answer" = "where is marble: cupboard" ] \
  || { echo "FAIL: replay /dev/null answered: $answer"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
echo "ok"
