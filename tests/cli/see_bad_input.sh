#!/usr/bin/env bash
# `selfsim see` on bad input: an unknown agent (with a suggestion) or a missing scene file is
# one clear message on stderr, nothing on stdout, and exit status 2.
set -euo pipefail
selfsim=$1
cd "$2"
check() {  # check EXPECTED_MESSAGE_PART ARGS...
  local expected=$1; shift
  set +e
  stdout=$("$selfsim" see "$@" 2>/tmp/see_bad_input_$$)
  status=$?
  set -e
  stderr=$(cat /tmp/see_bad_input_$$); rm -f /tmp/see_bad_input_$$
  [ "$status" = 2 ] || { echo "see $*: exit $status, expected 2"; exit 1; }
  [ -z "$stdout" ] || { echo "see $*: unexpected stdout: $stdout"; exit 1; }
  [[ "$stderr" == *"$expected"* ]] || { echo "see $*: stderr lacks '$expected': $stderr"; exit 1; }
}
check 'no agent `humna` in scene competitive_game; did you mean `human`?' \
  examples/competitive_game/scene.json --agent humna
check 'error' tests/no_such_scene.json
check '--agent: must not be empty' examples/competitive_game/scene.json --agent ""
echo "ok"
