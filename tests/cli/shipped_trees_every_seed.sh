#!/usr/bin/env bash
# The shipped trees meet their goals for every seed from 1 to 100 (issue 10): each motion action
# of examples/competitive_game/trees/ has its planner seed bound (the `seed` parameter), so
# `selfsim simulate --seed N` makes the same motions, frame for frame, for every N: the report
# (frames, action times, goals and the frames they were decided on) is the same bytes each time.
# The plans of the three conditions are checked the same way by plan_competitive_game.sh.
set -euo pipefail
selfsim=$1
cd "$2"
game=examples/competitive_game
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
seeds=${SELFSIM_SEEDS:-100}

check_tree() {  # TREE GOALSET
  local tree=$1 set=$2 name
  name=$(basename "$tree")
  "$selfsim" simulate $game/scene.json "$tree" --goals $game/trees/carry.goals --goals-name "$set" \
    --json --seed 1 > "$tmp/first.json"
  python3 - "$tmp/first.json" "$name" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
bad = [g for g in d['goals'] if g['status'] != 'satisfied']
if d['status'] != 'success' or bad:
    sys.exit(f"{sys.argv[2]}, seed 1: status {d['status']}, goals not met: {bad}")
PY
  for ((seed = 2; seed <= seeds; ++seed)); do
    "$selfsim" simulate $game/scene.json "$tree" --goals $game/trees/carry.goals \
      --goals-name "$set" --json --seed $seed > "$tmp/run.json"
    cmp -s "$tmp/first.json" "$tmp/run.json" || {
      echo "$name: --seed $seed differs from --seed 1:"
      diff "$tmp/first.json" "$tmp/run.json" | head -20
      exit 1
    }
  done
}

check_tree $game/trees/carry_hidden.json hidden
check_tree $game/trees/carry_hidden.xml hidden
check_tree $game/trees/carry_open.json seen
check_tree $game/trees/carry_open.xml seen
echo "the shipped trees meet their goals, with the same frames, for seeds 1 to $seeds"
