#!/usr/bin/env bash
# `selfsim simulate` refuses bad inputs with exit status 2 and a message with the place, and
# never leaves a partial trace file.
set -euo pipefail
selfsim=$1
cd "$2"
game=examples/competitive_game
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

expect_error() {  # expect_error PATTERN ARGS...: exit 2, stderr matching PATTERN, no stdout
  local pattern=$1; shift
  set +e
  "$selfsim" simulate "$@" > "$tmp/out" 2> "$tmp/err"
  local status=$?
  set -e
  if [ $status -ne 2 ]; then echo "exit $status (wanted 2) for: $*"; cat "$tmp/err"; exit 1; fi
  if ! grep -qE -- "$pattern" "$tmp/err"; then
    echo "message for '$*' does not match '$pattern':"; cat "$tmp/err"; exit 1
  fi
  if [ -s "$tmp/out" ]; then echo "output on error for: $*"; exit 1; fi
}

cat > "$tmp/grap.json" <<'TREE'
{"root": {"type": "Sequence", "children": [
  {"type": "Action", "action": "grap", "params": {"object": "cylinder", "hand": "right"}}]}}
TREE
cat > "$tmp/cylindr.json" <<'TREE'
{"root": {"type": "Action", "action": "grab", "params": {"object": "cylindr", "hand": "right"}}}
TREE
cat > "$tmp/broken.json" <<'TREE'
{"root": {"type": "Action", "action": "grab",
TREE

expect_error "no such file|cannot" $game/missing.json $game/trees/carry_open.json
expect_error "at /root/children/0/action: unknown action \`grap\` \(known actions: .*\); did you mean \`grab\`\?" \
  $game/scene.json "$tmp/grap.json"
expect_error "at /root/params/object: .*\`cylindr\`; did you mean \`cylinder\`\?" \
  $game/scene.json "$tmp/cylindr.json"
expect_error "broken.json:[0-9]+:[0-9]+: error: invalid JSON" $game/scene.json "$tmp/broken.json"
expect_error "no goal set \`hiden\` in the file; did you mean \`hidden\`\?" $game/scene.json \
  $game/trees/carry_hidden.json --goals $game/trees/carry.goals --goals-name hiden
expect_error "several goal sets; choose one with --goals-name \(seen, hidden\)" $game/scene.json \
  $game/trees/carry_hidden.json --goals $game/trees/carry.goals
expect_error "no-dir/trace.json: error: cannot write the file: .*no such file or directory" $game/scene.json $game/trees/carry_hidden.json \
  --trace "$tmp/no-dir/trace.json"
[ ! -e "$tmp/no-dir" ] || { echo "a partial trace was left"; exit 1; }
# A scene without a robot has nothing to simulate: an input error at its agents, not a crash.
expect_error "false_belief/scene.json: error: at /agents: the scene has no robot: there is nothing to simulate" \
  examples/false_belief/scene.json $game/trees/carry_open.json
# Options: empty values, --goals-name without --goals, seeds that are not whole numbers.
expect_error "--goals: must not be empty" $game/scene.json $game/trees/carry_open.json --goals ""
expect_error "--goals-name requires --goals" $game/scene.json $game/trees/carry_open.json \
  --goals-name hide
expect_error "--seed: must be a whole number from 0 to 18446744073709551615, got \`-1\`" \
  $game/scene.json $game/trees/carry_open.json --seed -1
expect_error "--seed: must be a whole number .*, got \`99999999999999999999999\`" \
  $game/scene.json $game/trees/carry_open.json --seed 99999999999999999999999
# Nested retries over an action that fails at once: one tick's work is bounded, and the tree
# is blamed at the node where the tick was cut.
cat > "$tmp/retries.json" <<'TREE'
{"root": {"type": "Retry", "attempts": 1000, "child": {"type": "Retry", "attempts": 1000,
  "child": {"type": "Retry", "attempts": 1000, "child": {"type": "Action", "action": "place",
  "params": {"object": "cylinder", "region": "robot_goal"}}}}}}
TREE
expect_error "retries.json: error: at /root/child/child.*: at frame 1, one tick did more than 1000000 node ticks" \
  $game/scene.json "$tmp/retries.json"
# Numbers are decimal: CLI11 alone would read 0x10 as 16.
expect_error "--max-frames: hex numbers are not read: write numbers in decimal, got \`0x10\`" \
  $game/scene.json $game/trees/carry_open.json --max-frames 0x10
# The trace may not replace an input file: the tree is left as it was.
cp $game/trees/carry_open.json "$tmp/tree.json"
expect_error "tree.json: error: cannot write the trace: it is the input file" \
  $game/scene.json "$tmp/tree.json" --trace "$tmp/tree.json"
cmp -s $game/trees/carry_open.json "$tmp/tree.json" || { echo "the trace replaced the tree"; exit 1; }
echo "ok"
