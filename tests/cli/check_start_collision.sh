#!/usr/bin/env bash
# `selfsim check` says whether each robot starts free of collision: the competitive game's robot
# does; a robot standing inside a wall gets a warning on stderr naming what it touches, and the
# summary says so, but the scene is still valid (exit 0: it can be observed, not moved).
set -euo pipefail
selfsim=$1
cd "$2"
out=$(mktemp); err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
# game_variant OUT CHANGE: the competitive game with its robot's files found from here and the
# Python statements CHANGE applied to `scene`, written to OUT.
game_variant() {
  python3 - examples/competitive_game/scene.json "$1" "$PWD" "$2" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
for agent in scene["agents"]:
    for key in ("urdf", "sidecar"):
        if key in agent:
            agent[key] = agent[key].replace("../..", sys.argv[3])
exec(sys.argv[4])
json.dump(scene, open(sys.argv[2], "w"))
PY
}
"$selfsim" check examples/competitive_game/scene.json >"$out" 2>"$err"
grep -qx '  robot at its start: free of collision' "$out" || { echo "game: no 'free' line"; cat "$out"; exit 1; }
[ ! -s "$err" ] || { echo "game: unexpected stderr: $(cat "$err")"; exit 1; }

scene=tests/data/scenes/robot_in_wall.json
set +e
"$selfsim" check $scene >"$out" 2>"$err"
status=$?
set -e
[ "$status" = 0 ] || { echo "robot_in_wall: exit $status, expected 0"; cat "$err"; exit 1; }
grep -Eq "^$scene: warning: at /agents/0: robot \`robot\` starts in collision: link \`[a-z_]+\` touches static body \`wall\` \(no motion can be planned from there\)$" "$err" \
  || { echo "robot_in_wall: unexpected stderr: $(cat "$err")"; exit 1; }
grep -Eq "^  robot at its start: in collision: link \`[a-z_]+\` touches static body \`wall\`$" "$out" \
  || { echo "robot_in_wall: unexpected summary:"; cat "$out"; exit 1; }

# A human standing inside the wall gets a warning too (the scene stays valid: exit 0).
human=$(mktemp --suffix=.json)
trap 'rm -f "$out" "$err" "$human"' EXIT
sed -e "s|\.\./\.\./\.\./robots|$PWD/robots|g" \
    -e 's|"base": {"x": 3, "y": 0, "yaw_deg": 180}|"base": {"x": 2.1, "y": 0.5, "yaw_deg": 180}|' \
    $scene > "$human"
"$selfsim" check "$human" >"$out" 2>"$err" || { echo "human in wall: exit $?"; cat "$err"; exit 1; }
grep -Fqx "$human: warning: at /agents/1: human \`sally\` stands inside a static body: torso touches static body \`wall\`" "$err" \
  || { echo "human in wall: unexpected stderr: $(cat "$err")"; exit 1; }
grep -Fqx "  sally at its start: inside a static body: torso touches static body \`wall\`" "$out" \
  || { echo "human in wall: unexpected summary:"; cat "$out"; exit 1; }
# An object inside a static body gets a warning (hidden there, out of every hand's reach): the
# game with its left occluder moved onto the robot's repository, and a cube sunk 1 cm into the
# table; one resting on the table's top, or touching the occluder's face, gets none.
objects=$(mktemp --suffix=.json)
trap 'rm -f "$out" "$err" "$human" "$objects"' EXIT
game_variant "$objects" '
scene["bodies"][1]["pose"]["xyz"][1] = 0.33
cube = {"kind": "cube", "shape": {"type": "box", "size": [0.1, 0.1, 0.1]}}
scene["objects"] += [dict(cube, id="sunk", pose={"xyz": [0.2, -0.2, 0.79]}),
                     dict(cube, id="resting", pose={"xyz": [0, -0.2, 0.8]}),
                     dict(cube, id="leaning", pose={"xyz": [0.4, 0.07, 1.0]})]'
"$selfsim" check "$objects" >"$out" 2>"$err" || { echo "objects inside: exit $?"; cat "$err"; exit 1; }
for line in "0: object \`cylinder\` starts inside static body \`occluder_left\`" \
            "1: object \`football\` starts inside static body \`occluder_left\`" \
            "4: object \`sunk\` starts inside static body \`table\`"; do
  grep -Fqx "$objects: warning: at /objects/$line (hidden in it, and no hand can reach it without touching it)" "$err" \
    || { echo "objects inside: no warning /objects/$line: $(cat "$err")"; exit 1; }
done
[ "$(wc -l <"$err")" = 3 ] || { echo "objects inside: other warnings: $(cat "$err")"; exit 1; }
grep -Fqx "  sunk at its start: inside static body \`table\`" "$out" \
  || { echo "objects inside: unexpected summary:"; cat "$out"; exit 1; }
# `plan` and `simulate` give the same warnings as `check`, before their work, on stderr only.
for command in "plan $objects examples/competitive_game/game.goals --goals open --max-sequences 1" \
               "simulate $objects examples/competitive_game/trees/carry_open.json --max-frames 1"; do
  set +e
  "$selfsim" $command >"$out" 2>"$err"
  set -e
  for line in "0: object \`cylinder\` starts inside static body \`occluder_left\`" \
              "4: object \`sunk\` starts inside static body \`table\`"; do
    grep -Fqx "$objects: warning: at /objects/$line (hidden in it, and no hand can reach it without touching it)" "$err" \
      || { echo "${command%% *}: no warning /objects/$line: $(cat "$err")"; exit 1; }
  done
  ! grep -q warning "$out" || { echo "${command%% *}: a warning on stdout"; exit 1; }
done

# A robot whose hand starts on an object at rest (the game's left arm at `front` reaches into the
# football) is told that a motion first lifts the hand off it, and one does.
front=$(mktemp --suffix=.json); lift=$(mktemp --suffix=.json)
trap 'rm -f "$out" "$err" "$human" "$objects" "$front" "$lift"' EXIT
game_variant "$front" 'scene["agents"][0]["posture"] = {"left": "front", "right": "home"}'
"$selfsim" check "$front" >"$out" 2>"$err" || { echo "front: exit $?"; cat "$err"; exit 1; }
grep -Fqx "$front: warning: at /agents/0: robot \`robot\` starts in collision: link \`left_hand_link\` touches object \`football\` (a motion first lifts that hand off it, if it can)" "$err" \
  || { echo "front: unexpected stderr: $(cat "$err")"; exit 1; }
echo '{"id": "lift", "root": {"type": "Action", "action": "posture", "params": {"hand": "left", "posture": "home"}}}' >"$lift"
"$selfsim" simulate "$front" "$lift" >"$out" 2>"$err" || { echo "front: the posture failed"; cat "$out"; exit 1; }

# A list that is empty is counted without a colon; a robot without hands says so.
empty=$(mktemp --suffix=.json)
trap 'rm -f "$out" "$err" "$human" "$objects" "$front" "$lift" "$empty"' EXIT
echo '{"name": "empty", "agents": [{"name": "ann", "kind": "human", "base": {"x": 0, "y": 0}}]}' >"$empty"
"$selfsim" check "$empty" >"$out" 2>"$err" || { echo "empty: exit $?"; cat "$err"; exit 1; }
for line in "  0 bodies" "  0 regions" "  0 objects"; do
  grep -Fqx "$line" "$out" || { echo "empty: no line '$line':"; cat "$out"; exit 1; }
done
echo "ok"
