#!/usr/bin/env bash
# `selfsim simulate` on the competitive game with the hand-written trees: carried openly along
# the path from the repository to the goal the cylinder is seen by the human (as the robot's model
# of the human perceives it); carried behind the back it never is. Decided by the real geometry,
# motions and minds. Also: JSON and XML trees agree, same seed same bytes, the trace is written.
set -euo pipefail
selfsim=$1
cd "$2"
game=examples/competitive_game
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { python3 -c "import json,sys; d=json.load(open('$1')); print($2)"; }

# Openly: the tree succeeds, the cylinder ends in the goal, and `eventually human sees robot
# carries cylinder` is met on a frame while the robot walks (not at the start).
"$selfsim" simulate $game/scene.json $game/trees/carry_open.json \
  --goals $game/trees/carry.goals --goals-name seen --json > "$tmp/open.json"
[ "$(field "$tmp/open.json" "d['status']")" = success ] || { echo "open tree did not succeed"; exit 1; }
[ "$(field "$tmp/open.json" "[o['region'] for o in d['final']['objects'] if o['id']=='cylinder'][0]")" = robot_goal ] \
  || { echo "open: cylinder not in robot_goal"; exit 1; }
[ "$(field "$tmp/open.json" "d['goals'][1]['goal']")" = "eventually human sees robot carries cylinder" ] \
  || { echo "open: unexpected goal text"; exit 1; }
[ "$(field "$tmp/open.json" "d['goals'][1]['status']")" = satisfied ] \
  || { echo "open: the human never saw the cylinder carried"; field "$tmp/open.json" "d['goals']"; exit 1; }
seen_frame=$(field "$tmp/open.json" "d['goals'][1]['frame']")
grab_end=$(field "$tmp/open.json" "d['actions'][0]['end_frame']")
[ "$seen_frame" -gt "$grab_end" ] || { echo "open: seen at frame $seen_frame, before the carry"; exit 1; }

# Behind the back: the tree succeeds, the cylinder ends in the goal, and `never human not-sees
# robot carries cylinder` holds to the end.
"$selfsim" simulate $game/scene.json $game/trees/carry_hidden.json \
  --goals $game/trees/carry.goals --goals-name hidden --json --trace "$tmp/trace.json" > "$tmp/hidden.json"
[ "$(field "$tmp/hidden.json" "d['status']")" = success ] || { echo "hidden tree did not succeed"; exit 1; }
[ "$(field "$tmp/hidden.json" "[g['status'] for g in d['goals']]")" = "['satisfied', 'satisfied']" ] \
  || { echo "hidden: goals not met"; field "$tmp/hidden.json" "d['goals']"; exit 1; }
[ "$(field "$tmp/hidden.json" "d['goals'][1]['goal']")" = "never human sees robot carries cylinder" ] \
  || { echo "hidden: unexpected goal text"; exit 1; }
frames=$(field "$tmp/hidden.json" "d['frames']")
[ "$(field "$tmp/trace.json" "len(d['frames'])")" -ge "$frames" ] || { echo "trace too short"; exit 1; }
python3 tests/tools/validate_trace.py . "$tmp/trace.json" > /dev/null \
  || { echo "the trace does not validate against docs/trace.schema.json"; exit 1; }

# The same tree as BehaviorTree.CPP XML gives the same report; the same seed the same bytes.
"$selfsim" simulate $game/scene.json $game/trees/carry_hidden.xml \
  --goals $game/trees/carry.goals --goals-name hidden --json > "$tmp/hidden_xml.json"
cmp -s "$tmp/hidden.json" "$tmp/hidden_xml.json" || { echo "XML and JSON trees differ"; exit 1; }
"$selfsim" simulate $game/scene.json $game/trees/carry_hidden.json \
  --goals $game/trees/carry.goals --goals-name hidden --json > "$tmp/again.json"
cmp -s "$tmp/hidden.json" "$tmp/again.json" || { echo "same inputs, different output"; exit 1; }

# The text report names each action with its times, the final state and the goals.
"$selfsim" simulate $game/scene.json $game/trees/carry_hidden.json \
  --goals $game/trees/carry.goals --goals-name hidden > "$tmp/hidden.txt"
grep -q "^simulate .*carry_hidden.json in .*scene.json: success after $frames frames" "$tmp/hidden.txt" \
  || { echo "text: no summary line"; cat "$tmp/hidden.txt"; exit 1; }
grep -q " posture hand=right posture=behind seed=1: success$" "$tmp/hidden.txt" || { echo "text: no posture line"; exit 1; }
grep -q "^  cylinder: in robot_goal at " "$tmp/hidden.txt" || { echo "text: no final cylinder"; exit 1; }
grep -q "^  never human sees robot carries cylinder: satisfied (frame $frames)$" "$tmp/hidden.txt" \
  || { echo "text: no goal line"; cat "$tmp/hidden.txt"; exit 1; }
# A tree still running at --max-frames stops there, says so, and exits 1.
printf '{"id": "w", "root": {"type": "Action", "action": "wait", "params": {"seconds": "100"}}}' \
  >"$tmp/wait.json"
status=0
"$selfsim" simulate $game/scene.json "$tmp/wait.json" --max-frames 60 >"$tmp/wait.txt" || status=$?
[ "$status" -eq 1 ] || { echo "frame limit: exit $status, expected 1"; exit 1; }
grep -q "^  stopped: still running at the frame limit of 60 frames (--max-frames)$" "$tmp/wait.txt" \
  || { echo "frame limit: not reported"; cat "$tmp/wait.txt"; exit 1; }
grep -q "running after 60 frames" "$tmp/wait.txt" || { echo "frame limit: not 60 frames"; exit 1; }
status=0
"$selfsim" simulate $game/scene.json "$tmp/wait.json" --max-frames 60 --json >"$tmp/wait.json.out" \
  || status=$?
grep -q '"stopped_at_frame_limit": 60' "$tmp/wait.json.out" || { echo "frame limit: not in JSON"; exit 1; }
echo "ok"
