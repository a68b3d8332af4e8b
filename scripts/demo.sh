#!/usr/bin/env bash
# The main job: set up, build, and show the competitive game's goal sets understood.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
build/selfsim parse examples/competitive_game/game.goals
