#!/usr/bin/env bash
# `selfsim see` on the competitive game: from the initial state each player sees its own
# repository's objects and neither sees the other's (the occluders hide them); the occluder also
# hides the robot standing at its repository from the human, while the robot, whose eyes are
# higher, sees the human.
set -euo pipefail
selfsim=$1
cd "$2"
scene=examples/competitive_game/scene.json
fail() { echo "$1"; echo "$out"; exit 1; }
# The status (seen / hidden) of one line "  KIND NAME FRACTION STATUS" of an observer's block.
status() {
  echo "$out" | awk -v who="$1" -v kind="$2" -v name="$3" '
    /^[^ ]/ { current = $1 }
    current == who && $1 == kind && $2 == name { print $4 }'
}
out=$("$selfsim" see "$scene")
[ "$(status human agent robot)" = hidden ] || fail "the occluder should hide the robot at its repository"
[ "$(status human object cylinder)" = hidden ] || fail "the human should not see the cylinder"
[ "$(status human object football)" = hidden ] || fail "the human should not see the football"
[ "$(status human object human_cylinder)" = seen ] || fail "the human should see its cylinder"
[ "$(status robot agent human)" = seen ] || fail "the robot should see the human"
[ "$(status robot object cylinder)" = seen ] || fail "the robot should see its cylinder"
[ "$(status robot object human_football)" = hidden ] || fail "the robot should not see the human's football"

# One agent only: the human's block alone.
out=$("$selfsim" see "$scene" --agent human)
[ "$(echo "$out" | grep -c '^[a-z].*(eye at')" = 1 ] || fail "--agent human should print one observer"
[ "$(status human agent robot)" = hidden ] || fail "--agent human: the robot should be hidden"

# Byte-for-byte the same output on a second run (determinism).
[ "$("$selfsim" see "$scene")" = "$("$selfsim" see "$scene")" ] || fail "output differs between runs"
echo "ok"
