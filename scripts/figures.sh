#!/usr/bin/env bash
# Makes the figures of docs/rendering.md again, into docs/images/ (or DIR): the decoy plan of the
# competitive game traced, then drawn in each view. Usage: scripts/figures.sh [SELFSIM] [DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
selfsim=${1:-build/selfsim}
out=${2:-docs/images}
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
game=examples/competitive_game
"$selfsim" plan $game/scene.json $game/game.goals --goals decoy --trace "$tmp/decoy.trace.json" \
  > /dev/null
"$selfsim" render "$tmp/decoy.trace.json" --view top --out "$out/decoy_top.svg"
"$selfsim" render "$tmp/decoy.trace.json" --view eyes --agent human --frame 121 \
  --out "$out/decoy_eyes.svg"
"$selfsim" render "$tmp/decoy.trace.json" --view timeline --out "$out/decoy_timeline.svg"
"$selfsim" render "$tmp/decoy.trace.json" --view search --out "$out/decoy_search.svg"
