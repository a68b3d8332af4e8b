#!/usr/bin/env bash
# `selfsim check` says whether each robot starts free of collision: the competitive game's robot
# does; a robot standing inside a wall gets a warning on stderr naming what it touches, and the
# summary says so, but the scene is still valid (exit 0: it can be observed, not moved).
set -euo pipefail
selfsim=$1
cd "$2"
out=$(mktemp); err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$selfsim" check examples/competitive_game/scene.json >"$out" 2>"$err"
grep -qx '  robot at its start: free of collision' "$out" || { echo "game: no 'free' line"; cat "$out"; exit 1; }
[ ! -s "$err" ] || { echo "game: unexpected stderr: $(cat "$err")"; exit 1; }

scene=tests/data/scenes/robot_in_wall.json
set +e
"$selfsim" check $scene >"$out" 2>"$err"
status=$?
set -e
[ "$status" = 0 ] || { echo "robot_in_wall: exit $status, expected 0"; cat "$err"; exit 1; }
grep -Eq "^$scene: warning: at /agents/0: robot 'robot' starts in collision: link '[a-z_]+' touches static body 'wall' \(no motion can be planned from there\)$" "$err" \
  || { echo "robot_in_wall: unexpected stderr: $(cat "$err")"; exit 1; }
grep -Eq "^  robot at its start: in collision: link '[a-z_]+' touches static body 'wall'$" "$out" \
  || { echo "robot_in_wall: unexpected summary:"; cat "$out"; exit 1; }
echo "ok"
