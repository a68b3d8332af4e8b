#!/usr/bin/env bash
# `selfsim see --json`: the documented fields (docs/perception.md) with the same verdicts as text.
set -euo pipefail
selfsim=$1
cd "$2"
out=$("$selfsim" see examples/competitive_game/scene.json --agent human --json)
fail() { echo "$1"; echo "$out"; exit 1; }
compact=$(echo "$out" | tr -d ' \n')
for field in '"scene":"competitive_game"' '"visibility_threshold":0.3' '"observers":[{' \
  '"agent":"human"' '"eye":{"xyz":[' '"yaw_deg":' '"holdings":[]'; do
  [[ "$compact" == *"$field"* ]] || fail "missing $field"
done
[[ "$compact" == *'"name":"robot","seen":false'* ]] || fail "the robot at its repository should be hidden"
[[ "$compact" == *'"id":"cylinder","seen":false'* ]] || fail "the cylinder should be hidden"
[[ "$compact" == *'"id":"football","seen":false'* ]] || fail "the football should be hidden"
[[ "$compact" == *'"visible_fraction":'* ]] || fail "missing visible fractions"
if command -v python3 >/dev/null; then
  echo "$out" | python3 -c 'import json, sys; json.load(sys.stdin)' || fail "not valid JSON"
fi
echo "ok"
