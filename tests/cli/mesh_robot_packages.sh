#!/usr/bin/env bash
# A robot with collision meshes and an SRDF through the command line: `--package-path` (and
# ROS_PACKAGE_PATH) finds its package:// meshes for every command that reads the scene; without
# them the error names the package and the URDF's line, exit 2. `simulate` runs the hidden carry
# tree to the goal with the SRDF's `behind` and `home` postures, the cylinder unseen; `plan` finds
# a hiding plan for the mesh robot itself, whose replay keeps the cylinder hidden with other
# seeds too (its motions are bound to the seeds it was checked with). A mesh file past
# the 200,000-triangle cap (written here, never stored) is exit 2 with the URDF's line.
set -euo pipefail
selfsim=$1
cd "$2"
out=$(mktemp); err=$(mktemp); big=$(mktemp -d)
trap 'rm -rf "$out" "$err" "$big"' EXIT
scene=tests/data/scenes/game_mesh_robot.json
urdf=tests/data/scenes/../robots/mesh_manipulator/urdf/robot.urdf
unset ROS_PACKAGE_PATH

expect_missing_package() {
  local what=$1; shift
  set +e
  "$selfsim" "$@" >"$out" 2>"$err"
  local status=$?
  set -e
  [ "$status" = 2 ] || { echo "$what: exit $status, expected 2"; cat "$err"; exit 1; }
  grep -qF "$urdf:31: error: link \`torso_link\`: mesh \`package://mesh_manipulator/meshes/torso.stl\`: package \`mesh_manipulator\` not found" "$err" \
    || { echo "$what: unexpected stderr: $(cat "$err")"; exit 1; }
}
expect_missing_package "check" check $scene
expect_missing_package "see" see $scene
expect_missing_package "simulate" simulate $scene examples/competitive_game/trees/carry_hidden.json
expect_missing_package "check, elsewhere" check $scene --package-path /nonexistent

"$selfsim" check $scene --package-path tests/data/robots >"$out"
grep -q "robot (robot mesh_manipulator, 10 joints, hands left, right)" "$out" \
  || { echo "check: unexpected output:"; cat "$out"; exit 1; }
ROS_PACKAGE_PATH="/nonexistent:$PWD/tests/data/robots" "$selfsim" see $scene >/dev/null
"$selfsim" see $scene --package-path /nonexistent --package-path tests/data/robots >/dev/null

"$selfsim" simulate $scene examples/competitive_game/trees/carry_hidden.json \
  --package-path tests/data/robots >"$out"
for posture in behind home; do
  grep -q "posture hand=right posture=$posture seed=1: success" "$out" \
    || { echo "simulate: the SRDF's posture $posture was not used:"; cat "$out"; exit 1; }
done
grep -q "cylinder: in robot_goal" "$out" || { echo "simulate: not carried:"; cat "$out"; exit 1; }
# The shipped hidden carry keeps the cylinder hidden from the human with the mesh robot's body
# too (on this engine; the issue saw it on frame 93 with an earlier one); and a plan
# made for the mesh robot does, replayed with any seed.
"$selfsim" simulate $scene examples/competitive_game/trees/carry_hidden.json \
  --goals examples/competitive_game/trees/carry.goals --goals-name hidden \
  --package-path tests/data/robots >"$out"
grep -q "never human sees robot carries cylinder: satisfied" "$out" \
  || { echo "simulate: the shipped hidden carry is seen with the mesh robot:"; cat "$out"; exit 1; }
tree="$big/hide.json"
"$selfsim" plan $scene examples/competitive_game/game.goals --goals hide \
  --package-path tests/data/robots --tree "$tree" >"$out"
grep -q "^plan hide in $scene: found" "$out" || { echo "plan: no hiding plan:"; cat "$out"; exit 1; }
for seed in 1 2 3; do
  "$selfsim" simulate $scene "$tree" --goals examples/competitive_game/game.goals \
    --goals-name hide --package-path tests/data/robots --seed $seed >"$out"
  for goal in "finally cylinder in robot_goal" "never human sees robot carries cylinder"; do
    grep -q "$goal: satisfied" "$out" \
      || { echo "simulate the plan, seed $seed: $goal not met:"; cat "$out"; exit 1; }
  done
done
# The plan's account ends with the command that simulates the written tree again: it names the
# package path the robot's meshes need (and quotes a path with a space), so it runs as printed.
tree="$big/open plan.json"
"$selfsim" plan $scene examples/competitive_game/game.goals --goals open \
  --package-path tests/data/robots --tree "$tree" >"$out"
again=$(sed -n 's/^tree: .* (\(selfsim simulate .*\))$/\1/p' "$out")
[ "$again" = "selfsim simulate $scene '$tree' --seed 1 --package-path tests/data/robots" ] \
  || { echo "plan: the command to simulate the tree again: $again"; cat "$out"; exit 1; }
eval "\"\$selfsim\" ${again#selfsim }" >"$out"
grep -q "cylinder: in robot_goal" "$out" \
  || { echo "the printed command does not carry the cylinder:"; cat "$out"; exit 1; }
# The mesh robot's package again, its torso a binary STL of 200,001 triangles (10 MB).
cp -r tests/data/robots/mesh_manipulator "$big/"
python3 - "$big/mesh_manipulator/meshes/torso.stl" <<'PY'
import struct, sys
count = 200001
with open(sys.argv[1], "wb") as out:
    out.write(b" " * 80 + struct.pack("<I", count))
    for i in range(count):
        x, y = (i % 1000) * 0.001, (i // 1000) * 0.001
        out.write(struct.pack("<12fH", 0, 0, 1, x, y, 0, x + 0.0005, y, 0, x, y + 0.0005, 0, 0))
PY
set +e
"$selfsim" check $scene --package-path "$big" >"$out" 2>"$err"
status=$?
set -e
[ "$status" = 2 ] || { echo "check, too many triangles: exit $status, expected 2"; cat "$err"; exit 1; }
grep -qF "$urdf:31: error: link \`torso_link\`: mesh \`package://mesh_manipulator/meshes/torso.stl\`: cannot read \`$big/mesh_manipulator/meshes/torso.stl\`: it has more than 200000 triangles" "$err" \
  || { echo "check, too many triangles: unexpected stderr: $(cat "$err")"; exit 1; }
echo ok
