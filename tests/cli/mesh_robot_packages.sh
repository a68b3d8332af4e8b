#!/usr/bin/env bash
# A robot with collision meshes and an SRDF through the command line: `--package-path` (and
# ROS_PACKAGE_PATH) finds its package:// meshes for every command that reads the scene; without
# them the error names the package and the URDF's line, exit 2. `simulate` runs the hidden carry
# tree to the goal with the SRDF's `behind` and `home` postures (whether it stays hidden depends
# on motions bound for the primitive robot, so the sight goal is not asked here).
set -euo pipefail
selfsim=$1
cd "$2"
out=$(mktemp); err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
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
echo ok
