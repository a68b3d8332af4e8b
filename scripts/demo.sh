#!/usr/bin/env bash
# The main job: set up, build, show the competitive game's goal sets understood, then imagine
# two hand-written ways of carrying the cylinder to the robot's goal and judge each against
# the `hide` goals: carried openly the human sees it; carried behind the back, never.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
game=examples/competitive_game
echo "== the goal script, understood"
build/selfsim parse $game/game.goals
# `simulate` exits 0 when the tree succeeds and every goal holds, 1 when a goal fails (as it
# must for the open carry), 2 on bad input.
for tree in carry_open:1 carry_hidden:0; do
  name=${tree%:*} expected=${tree#*:}
  echo
  echo "== imagining $name against the hide goals"
  status=0
  build/selfsim simulate $game/scene.json $game/trees/$name.json --goals $game/game.goals \
    --goals-name hide || status=$?
  if [ "$status" != "$expected" ]; then
    echo "demo: simulate $name exited $status, expected $expected" >&2
    exit 1
  fi
done
