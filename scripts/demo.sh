#!/usr/bin/env bash
# The main job: set up, build, show the competitive game's goal sets understood, then plan the
# paper's three conditions (Fig. 2): `open`, `hide` and `decoy`, each found by the search from
# the geometry alone, and print the decoy plan in full: which actions, and who saw what when.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
game=examples/competitive_game
echo "== the goal script, understood"
build/selfsim parse $game/game.goals
mkdir -p build/plans
# `plan` exits 0 when it finds a plan, 1 when it does not (the closest sequence is printed),
# 2 on bad input.
for goals in open hide; do
  echo
  echo "== planning the $goals condition"
  build/selfsim plan $game/scene.json $game/game.goals --goals $goals \
    --tree build/plans/$goals.json | sed -n '1,/^goals:/p' | sed '$d'
done
echo
echo "== planning the decoy condition"
build/selfsim plan $game/scene.json $game/game.goals --goals decoy --tree build/plans/decoy.json
echo
echo "== the decoy plan, imagined again from its tree (selfsim simulate)"
build/selfsim simulate $game/scene.json build/plans/decoy.json --goals $game/game.goals \
  --goals-name decoy | sed -n '/^goals/,$p'
