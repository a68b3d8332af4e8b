#!/usr/bin/env bash
# The cooperative example meets its goal for every seed from 1 to 100 (issue 10): `selfsim plan
# --events` replays the story, then searches from its end with `--seed N`; for every N the plan is
# found, its goal is met, and every motion action of the plan's tree carries the seed N it was
# checked with. `simulate` cannot start from a story's end, so each seed is a plan of its own
# (one python check reads them all at the end); SELFSIM_SEEDS=N for fewer.
set -euo pipefail
selfsim=$1
cd "$2"
coop=examples/cooperative
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
seeds=${SELFSIM_SEEDS:-100}
for ((seed = 1; seed <= seeds; ++seed)); do
  status=0
  "$selfsim" plan $coop/scene.json $coop/cooperative.goals --events $coop/story.events \
    --seed $seed --json --tree "$tmp/tree.$seed.json" > "$tmp/plan.$seed.json" || status=$?
  [ "$status" = 0 ] || { echo "cooperative, --seed $seed: plan exited $status"; exit 1; }
done
python3 - "$tmp" "$seeds" <<'PY'
import json, sys
tmp, seeds = sys.argv[1], int(sys.argv[2])
motion = ('grab', 'navigate', 'place', 'posture', 'turn', 'point_at')
for seed in range(1, seeds + 1):
    plan = json.load(open(f'{tmp}/plan.{seed}.json'))
    tree = json.load(open(f'{tmp}/tree.{seed}.json'))
    bad = [g['goal'] for g in plan['goals'] if g['status'] != 'satisfied']
    if plan['status'] != 'found' or bad or not plan['actions']:
        sys.exit(f"cooperative, --seed {seed}: {plan['status']}, goals not met: {bad}")
    def actions(node):
        if node.get('type') == 'Action':
            yield node
        for child in node.get('children', []) + ([node['child']] if 'child' in node else []):
            yield from actions(child)
    unbound = [n['action'] for n in actions(tree['root'])
               if n['action'] in motion and n['params'].get('seed') != str(seed)]
    if unbound:
        sys.exit(f"cooperative, --seed {seed}: motion actions without seed {seed}: {unbound}")
print(f"the cooperative plan is found and meets its goal for seeds 1 to {seeds}")
PY
