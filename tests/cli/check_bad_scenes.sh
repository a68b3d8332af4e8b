#!/usr/bin/env bash
# `selfsim check` on every bad scene: exit status 2, the error with its place on stderr, nothing
# on stdout.
set -euo pipefail
selfsim=$1
cd "$2"
bad=tests/data/scenes/bad
failures=0
expect() {  # expect FILE FIRST_LINE_OF_STDERR
  local out err status
  err=$(mktemp); out=$(mktemp)
  set +e; "$selfsim" check "$1" >"$out" 2>"$err"; status=$?; set -e
  if [ "$status" -ne 2 ]; then echo "$1: exit $status, expected 2"; failures=$((failures + 1)); fi
  if [ -s "$out" ]; then echo "$1: printed to stdout:"; cat "$out"; failures=$((failures + 1)); fi
  if [ "$(head -n 1 "$err")" != "$2" ]; then
    echo "$1: got:      $(head -n 1 "$err")"; echo "$1: expected: $2"; failures=$((failures + 1))
  fi
  rm -f "$out" "$err"
}
expect $bad/malformed.json "$bad/malformed.json:4:24: error: invalid JSON: syntax error while parsing object - unexpected string literal; expected '}'"
expect $bad/wrong_type.json "$bad/wrong_type.json: error: at /agents/2/fov_deg: expected a positive number, got a string"
expect $bad/missing_field.json "$bad/missing_field.json: error: at /objects/1: missing field \`shape\`"
expect $bad/unknown_field.json "$bad/unknown_field.json: error: at /objects/0/color: unknown field \`color\`; did you mean \`colour\`?"
expect $bad/unknown_region.json "$bad/unknown_region.json: error: at /objects/2/in: unknown region \`shelv\`; did you mean \`shelf\`?"
expect $bad/unknown_track.json "$bad/unknown_track.json: error: at /agents/2/gaze/track: unknown agent \`robott\`; did you mean \`robot\`?"
expect $bad/unknown_shape.json "$bad/unknown_shape.json: error: at /objects/0/shape/type: unknown shape type \`sphre\` (expected box, cylinder, sphere or capsule); did you mean \`sphere\`?"
expect $bad/unknown_posture.json "$bad/unknown_posture.json: error: at /agents/0/posture/right: hand \`right\` has no posture \`behnd\`; did you mean \`behind\`?"
expect $bad/unknown_agent_kind.json "$bad/unknown_agent_kind.json: error: at /agents/1/kind: unknown agent kind \`humam\`: expected \`robot\` or \`human\`; did you mean \`human\`?"
expect $bad/unknown_hand.json "$bad/unknown_hand.json: error: at /objects/3/held_by/hand: agent \`robot\` has no hand \`middle\`"
expect $bad/duplicate_name.json "$bad/duplicate_name.json: error: at /objects/1/id: the name \`shelf\` is already used by the region at /regions/1/name"
expect $bad/bad_threshold.json "$bad/bad_threshold.json: error: at /settings/visibility_threshold: expected a fraction in (0, 1], got 1.5"
expect $bad/joint_out_of_limits.json "$bad/joint_out_of_limits.json: error: at /agents/0/joints/left_elbow: value 3.0 is outside the joint's limits [0, 2.4]"
expect $bad/root_not_robot.json "$bad/root_not_robot.json: error: at /settings/root_agent: the root agent \`sally\` must be a robot"
expect $bad/two_placements.json "$bad/two_placements.json: error: at /objects/1: object \`can\`: give exactly one of \`pose\`, \`in\` (a region) and \`held_by\`"
expect $bad/missing_urdf.json "$bad/missing_urdf.json: error: at /agents/0/urdf: cannot read \`../../../../robots/mobile_manipulator/no_such_robot.urdf\` (robots/mobile_manipulator/no_such_robot.urdf): no such file"
expect $bad/bad_urdf.json "$bad/robot_unclosed.urdf:49:59: error: invalid URDF: malformed XML: Failed to read Element name"
expect $bad/hex_urdf.json "$bad/robot_hex.urdf:37:13: error: invalid URDF: joint \`head_pan\`: <origin> attribute \`xyz\`: hex numbers are not read: write numbers in decimal, got \`0x10\`"
expect $bad/no_such_scene.json "$bad/no_such_scene.json: error: cannot read the scene file: no such file"
expect $bad/number_overflow.json "$bad/number_overflow.json:3:30: error: invalid JSON: the number 1e400 is too large"
[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
echo "ok"
