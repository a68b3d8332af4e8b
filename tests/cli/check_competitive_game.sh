#!/usr/bin/env bash
# `selfsim check` on the competitive game and its goals: exit 0 and the summary of the layout.
set -euo pipefail
selfsim=$1
cd "$2"
expected='scene competitive_game (examples/competitive_game/scene.json): ok
  settings: frame rate 30/s, mind depth 2, visibility threshold 0.3, root agent robot
  3 bodies: table, occluder_left, occluder_right
  5 regions: room (room), robot_repository (repository in room), robot_goal (goal in room), human_repository (repository in room), human_goal (goal in room)
  4 objects: cylinder (cylinder, red, in robot_repository), football (football, brown, in robot_repository), human_cylinder (cylinder, red, in human_repository), human_football (football, brown, in human_repository)
  2 agents: robot (robot mobile_manipulator, 10 joints, hands left, right), human (human, gaze tracks robot)
  robot at its start: free of collision
goals examples/competitive_game/game.goals: ok, 3 goal sets (decoy, hide, open), 6 goals, every name found in the scene'
actual=$("$selfsim" check examples/competitive_game/scene.json examples/competitive_game/game.goals)
if [ "$actual" != "$expected" ]; then
  echo "unexpected output:"; diff <(echo "$expected") <(echo "$actual") || true
  exit 1
fi
# The scene alone: the same summary without the goals line.
scene_only=$("$selfsim" check examples/competitive_game/scene.json)
[ "$scene_only" = "$(echo "$expected" | head -n 7)" ] || { echo "scene-only output differs"; exit 1; }
echo "ok"
