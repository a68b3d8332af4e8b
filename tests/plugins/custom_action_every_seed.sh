#!/usr/bin/env bash
# The custom_action example meets its goals for every seed from 1 to 100 (issue 10): its tree
# (examples/custom_action/wave.json) binds the planner seed of its motion actions (`turn` and
# the plugin's `wave`), so `selfsim simulate --seed N` makes the same motions, frame for frame,
# for every N: the report (frames, action times, goals and the frames they were decided on) is
# the same bytes each time, every action succeeds and wave.goals is met.
#   custom_action_every_seed.sh SELFSIM SOURCE_DIR WAVE_PLUGIN
set -euo pipefail
selfsim=$1
cd "$2"
wave=$3
example=examples/custom_action
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
seeds=${SELFSIM_SEEDS:-100}

run() {  # SEED OUT
  "$selfsim" simulate examples/competitive_game/scene.json $example/wave.json --plugin "$wave" \
    --goals $example/wave.goals --json --seed "$1" > "$2"
}
run 1 "$tmp/first.json"
python3 - "$tmp/first.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
failed = [a['action'] for a in d['actions'] if a['outcome'] != 'success']
unmet = [g for g in d['goals'] if g['status'] != 'satisfied']
if d['status'] != 'success' or failed or unmet or len(d['actions']) != 3:
    sys.exit(f"wave.json, seed 1: status {d['status']}, actions failed: {failed}, goals not met: {unmet}")
PY
for ((seed = 2; seed <= seeds; ++seed)); do
  run $seed "$tmp/run.json"
  cmp -s "$tmp/first.json" "$tmp/run.json" || {
    echo "wave.json: --seed $seed differs from --seed 1:"
    diff "$tmp/first.json" "$tmp/run.json" | head -20
    exit 1
  }
done
echo "the custom_action example meets its goals, with the same frames, for seeds 1 to $seeds"
