#!/usr/bin/env bash
# `selfsim view` refuses a bad trace with its place and exit status 2, writes no page then, and
# writes the same page for the same trace.
set -euo pipefail
selfsim=$1
cd "$2"
game=examples/competitive_game
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

expect_error() {  # expect_error PATTERN TRACE: exit 2, stderr matching PATTERN, no page written
  local pattern=$1 trace=$2
  set +e
  "$selfsim" view "$trace" --out "$tmp/page" > "$tmp/out" 2> "$tmp/err"
  local status=$?
  set -e
  if [ $status -ne 2 ]; then echo "exit $status (wanted 2) for $trace"; cat "$tmp/err"; exit 1; fi
  if ! grep -qE -- "$pattern" "$tmp/err"; then
    echo "message for $trace does not match '$pattern':"; cat "$tmp/err"; exit 1
  fi
  if [ -s "$tmp/out" ] || [ -e "$tmp/page" ]; then echo "output on error for $trace"; exit 1; fi
}

shape='{"owner": {"kind": "object", "name": "cup"}, "primitive": "sphere", "radius": 0.05,
  "position": [0, 0, 1], "rotation": [1, 0, 0, 0]}'
trace() {  # trace FRAME_SHAPE [TOP_LEVEL_EXTRA]: a one-frame trace
  printf '{"format": "selfsim-trace", "version": 1, "static_shapes": [], %s
    "frames": [{"frame": 1, "time_s": 0.033, "shapes": [%s]}]}' "${2:-}" "$1"
}
printf '{"format": "selfsim-trace", "version": 1,\n  "frames": [' > "$tmp/cut.json"
trace "$shape" > "$tmp/good.json"
trace "$shape" '"format": "other",' | sed 's/"format": "selfsim-trace", //' > "$tmp/format.json"
trace "$shape" | sed 's/"version": 1/"version": 3/' > "$tmp/version.json"
trace "${shape/\"primitive\": \"sphere\"/\"primitive\": \"mesh\"}" > "$tmp/mesh.json"
trace "${shape/\[0, 0, 1\]/[0, 0]}" > "$tmp/position.json"
trace "${shape/\"name\": \"cup\"/\"name\": 7}" > "$tmp/name.json"
trace "$shape" '"search": {"sequences": [{"id": 0, "actions": [], "end": 5}]},' > "$tmp/search.json"
printf '[1, 2]' > "$tmp/array.json"

expect_error "no such file|cannot read" "$tmp/missing.json"
expect_error "cut.json:2:[0-9]+: error: invalid JSON" "$tmp/cut.json"
expect_error "array.json: error: at /: expected a selfsim trace" "$tmp/array.json"
expect_error "format.json: error: at /format: not a selfsim trace: the format is \`other\`" "$tmp/format.json"
expect_error "version.json: error: at /version: trace version 3 is not one this viewer reads" "$tmp/version.json"
expect_error "mesh.json: error: at /frames/0/shapes/0/primitive: unknown primitive \`mesh\`" "$tmp/mesh.json"
expect_error "position.json: error: at /frames/0/shapes/0/position: expected 3 numbers, got 2" "$tmp/position.json"
expect_error "name.json: error: at /frames/0/shapes/0/owner/name: " "$tmp/name.json"
expect_error "search.json: error: at /search/sequences/0/end: expected a string" "$tmp/search.json"

# --out naming a file that is not a page, or the trace itself.
touch "$tmp/plain"
set +e
"$selfsim" view "$tmp/good.json" --out "$tmp/plain" 2> "$tmp/err"; status=$?
set -e
[ $status -eq 2 ] && grep -q "plain: error: cannot write the page: it is not a folder" "$tmp/err" ||
  { echo "--out onto a file: exit $status"; cat "$tmp/err"; exit 1; }

# A good trace: one page, the trace inside with no `<` left to end its script; the same page
# again for the same trace; the default place beside the trace.
trace "${shape/\"cup\"/\"cup<\/script>\"}" > "$tmp/angle.json"
"$selfsim" view "$tmp/angle.json" --out "$tmp/a" > /dev/null
"$selfsim" view "$tmp/angle.json" --out "$tmp/b.html" > /dev/null
cmp "$tmp/a/index.html" "$tmp/b.html"
[ "$(grep -c '</script>' "$tmp/b.html")" -eq 2 ] || { echo "a </script> leaked into the page"; exit 1; }
grep -q 'cup\\u003c/script>' "$tmp/b.html"
"$selfsim" view "$tmp/good.json" > "$tmp/out"
grep -q "wrote $tmp/good-view/index.html (1 frame;" "$tmp/out" || { cat "$tmp/out"; exit 1; }
echo "view_bad_inputs: all passed"
