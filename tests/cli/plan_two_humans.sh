#!/usr/bin/env bash
# `selfsim plan` with two people who must not see the cylinder (tests/data/scenes/
# game_two_humans.json, docs/planning.md "Two humans"): by default the concealing headings and
# poses are offered for a secret two or more people must not see, and the plan is found;
# `--no-concealing-headings` takes them away and the same budget finds nothing. The plan's tree,
# simulated again, keeps the cylinder from both and puts it in the goal.
set -euo pipefail
selfsim=$1
cd "$2"
scene=tests/data/scenes/game_two_humans.json
goals=tests/data/goals/two_humans.goals
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "plan_two_humans: $1"; exit 1; }

status=0
"$selfsim" plan $scene $goals --goals hide_from_each --max-sequences 600 \
  --tree "$tmp/plan.json" > "$tmp/found.txt" || status=$?
[ "$status" = 0 ] || { cat "$tmp/found.txt"; fail "hidden from both: exit $status, expected 0"; }
cat > "$tmp/check.goals" <<'GOALS'
goals check {
  cylinder in robot_goal
  alice sees robot carries cylinder
  bob sees robot carries cylinder
}
GOALS
# Exit 1: the two `eventually ... sees` goals, which the plan must leave unmet, are not met.
status=0
"$selfsim" simulate $scene "$tmp/plan.json" --goals "$tmp/check.goals" --json > "$tmp/sim.json" ||
  status=$?
[ "$status" = 1 ] || fail "the plan's tree, simulated again: exit $status, expected 1"
python3 - "$tmp/sim.json" <<'PY' || fail "the plan's tree, simulated again, does not hide it from both"
import json, sys
report = json.load(open(sys.argv[1]))
status = {g["goal"]: g["status"] for g in report["goals"]}
assert status["finally cylinder in robot_goal"] == "satisfied", status
assert status["eventually alice sees robot carries cylinder"] == "failed", status
assert status["eventually bob sees robot carries cylinder"] == "failed", status
PY

status=0
"$selfsim" plan $scene $goals --goals hide_from_each --max-sequences 300 --no-concealing-headings \
  > "$tmp/plain.txt" || status=$?
[ "$status" = 1 ] || fail "without the concealing headings: exit $status, expected 1 (not found)"
status=0
"$selfsim" plan $scene $goals --goals hide_from_each --concealing-headings --no-concealing-headings \
  > /dev/null 2> "$tmp/err" || status=$?
[ "$status" = 2 ] || fail "both --concealing-headings and --no-concealing-headings: exit $status"
echo ok
