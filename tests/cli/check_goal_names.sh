#!/usr/bin/env bash
# `selfsim check SCENE GOALS`: a goal naming something the scene lacks fails with exit status 2,
# the goal file's place and a suggestion; a missing goal file fails the same way.
set -euo pipefail
selfsim=$1
cd "$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'goals g {\n  cylinder in robot_gaol\n}\n' >"$tmp/typo.goals"
set +e
"$selfsim" check examples/competitive_game/scene.json "$tmp/typo.goals" >"$tmp/out" 2>"$tmp/err"
status=$?
set -e
[ "$status" -eq 2 ] || { echo "exit $status, expected 2"; exit 1; }
[ ! -s "$tmp/out" ] || { echo "printed to stdout:"; cat "$tmp/out"; exit 1; }
grep -q "^$tmp/typo.goals:2:15: error: .*robot_gaol.*did you mean .robot_goal." "$tmp/err" ||
  { echo "unexpected error:"; cat "$tmp/err"; exit 1; }
set +e
"$selfsim" check examples/competitive_game/scene.json "$tmp/none.goals" >"$tmp/out" 2>"$tmp/err"
status=$?
set -e
[ "$status" -eq 2 ] || { echo "missing goals: exit $status, expected 2"; exit 1; }
grep -q "^$tmp/none.goals" "$tmp/err" || { echo "unexpected error:"; cat "$tmp/err"; exit 1; }
# Goals are compiled as simulate compiles them: one deeper than the scene's minds (depth 2) fails.
printf 'goals deep {\n  always human knows robot knows human knows cylinder in robot_goal\n}\n' \
  >"$tmp/deep.goals"
set +e
"$selfsim" check examples/competitive_game/scene.json "$tmp/deep.goals" >"$tmp/out" 2>"$tmp/err"
status=$?
set -e
[ "$status" -eq 2 ] || { echo "too deep: exit $status, expected 2"; exit 1; }
grep -qx "$tmp/deep.goals:2:34: error: this goes 3 minds deep, but the scene's minds go 2 deep (mind_depth)" \
  "$tmp/err" || { echo "too deep: unexpected error:"; cat "$tmp/err"; exit 1; }
echo "ok"
