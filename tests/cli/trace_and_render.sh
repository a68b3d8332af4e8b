#!/usr/bin/env bash
# Traces of plan, simulate and replay validate against docs/trace.schema.json; their sight lines
# re-checked from the trace's shapes alone (tests/tools/recheck_sight.py, no engine code) agree
# with what the trace says each agent saw; `selfsim render` writes well-formed SVG that holds
# what it claims (one path per moving thing, one sight line per deciding line of the frame, one
# row per goal, one bar per action, one node per sequence tried); bad traces exit 2, placed.
# Usage: trace_and_render.sh SELFSIM SOURCE_DIR
set -euo pipefail
selfsim=$(realpath "$1")
cd "$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
game=examples/competitive_game

"$selfsim" plan $game/scene.json $game/game.goals --goals decoy --trace "$tmp/decoy.json" > /dev/null
"$selfsim" plan $game/scene.json $game/game.goals --goals hide --trace "$tmp/hide.json" \
  --trace-shapes-every 7 > /dev/null
"$selfsim" simulate $game/scene.json $game/trees/carry_hidden.json --goals $game/trees/carry.goals \
  --goals-name hidden --trace "$tmp/simulate.json" > /dev/null
"$selfsim" replay examples/false_belief/scene.json examples/false_belief/sally_anne.events \
  --trace "$tmp/replay.json" > /dev/null
python3 tests/tools/validate_trace.py . "$tmp"/decoy.json "$tmp"/hide.json "$tmp"/simulate.json \
  "$tmp"/replay.json || fail "a trace does not validate"

# The schema and the checks behind it reject what they should.
python3 - "$tmp" <<'PY' || exit 1
import json, subprocess, sys
tmp = sys.argv[1]
trace = json.load(open(tmp + "/decoy.json"))
def rejected(change, name):
    bad = json.loads(json.dumps(trace))
    change(bad)
    path = "%s/bad_%s.json" % (tmp, name)
    json.dump(bad, open(path, "w"))
    result = subprocess.run(["python3", "tests/tools/validate_trace.py", ".", path],
                            capture_output=True, text=True)
    if result.returncode == 0:
        sys.exit("FAIL: the validator accepted a trace with " + name)
rejected(lambda t: t.pop("kind"), "no kind")
rejected(lambda t: t["frames"][3]["sight_lines"][0].update(visible="yes"), "a string for visible")
rejected(lambda t: t["search"]["sequences"][5].update(parent=99), "a parent after its child")
rejected(lambda t: t["frames"][3]["sight_lines"][0].update(seen=not t["frames"][3]["sight_lines"][0]["seen"]),
         "a verdict unlike the percept")
PY

# Decoy: the search is there and its chosen sequence met the goals; the human never sees the
# cylinder's line clear, and sees the football's on some frame.
python3 - "$tmp/decoy.json" <<'PY' || exit 1
import json, sys
t = json.load(open(sys.argv[1]))
assert t["kind"] == "plan" and t["version"] == 2
s = t["search"]
assert s["chosen"] >= 0 and s["sequences"][s["chosen"]]["end"] == "met", "no chosen sequence"
assert len(s["sequences"]) >= 2 and any(q["end"] != "met" for q in s["sequences"])
lines = [l for f in t["frames"] for l in f["sight_lines"]]
cyl = [l for l in lines if l["target"]["name"] == "cylinder" and l["path"] == ["human"]]
ball = [l for l in lines if l["target"]["name"] == "football" and l["path"] == ["human"]]
assert cyl and not any(l["visible"] for l in cyl), "the human's line to the cylinder was clear"
assert all(l["blocker"] is not None or not l["in_view"] for l in cyl), "unblocked hidden line"
assert any(l["visible"] for l in ball), "the human never saw the football"
PY

# Sight lines re-checked from the shapes alone.
python3 tests/tools/recheck_sight.py "$tmp/decoy.json" 100 || fail "decoy: sight lines disagree"
python3 tests/tools/recheck_sight.py "$tmp/simulate.json" 50 || fail "simulate: sight lines disagree"

# --trace-shapes-every keeps shapes on every 7th frame, the first and the last.
python3 - "$tmp/hide.json" <<'PY' || exit 1
import json, sys
f = json.load(open(sys.argv[1]))["frames"]
with_shapes = [x["frame"] for x in f if "shapes" in x]
want = sorted({f[0]["frame"], f[-1]["frame"]} | {x["frame"] for x in f if x["frame"] % 7 == 0})
assert with_shapes == want, (with_shapes[:5], want[:5])
PY

# The figures.
for view in top eyes timeline search; do
  "$selfsim" render "$tmp/decoy.json" --view $view --out "$tmp/$view.svg" || fail "render $view"
done
"$selfsim" render "$tmp/decoy.json" --view eyes --agent human --frame 40 --out "$tmp/eyes40.svg"
"$selfsim" render "$tmp/replay.json" --view top --out "$tmp/replay_top.svg" || fail "replay top"
python3 - "$tmp" <<'PY' || exit 1
import json, sys
import xml.etree.ElementTree as ET
tmp = sys.argv[1]
NS = "{http://www.w3.org/2000/svg}"
t = json.load(open(tmp + "/decoy.json"))
def svg(name):
    return ET.parse("%s/%s.svg" % (tmp, name)).getroot()   # raises on malformed XML
def with_class(root, tag, cls):
    return [e for e in root.iter(NS + tag) if e.get("class") == cls]
# top: one path per moving thing, one sight line per deciding line of the frame shown.
top = svg("top")
moving = set()
first = {}
for f in t["frames"]:
    seen = set()
    for s in f.get("shapes", []):
        key = (s["owner"]["kind"], s["owner"]["name"])
        if key in seen: continue
        seen.add(key)
        if key in first and any(abs(a - b) > 1e-6 for a, b in zip(first[key], s["position"])):
            moving.add(key[1])
        first.setdefault(key, s["position"])
paths = [e.get("data-owner") for e in with_class(top, "polyline", "path")]
assert sorted(paths) == sorted(moving), ("paths", paths, moving)
assert {"robot", "cylinder", "football"} <= set(paths)
title = "".join(next(top.iter(NS + "text")).itertext())
shown = int(title.split("frame ")[1].split(" ")[0])
frame = [f for f in t["frames"] if f["frame"] == shown][0]
sights = with_class(top, "line", "sight")
assert len(sights) == len(frame["sight_lines"]) > 0, (len(sights), len(frame["sight_lines"]))
for e, l in zip(sights, frame["sight_lines"]):
    assert e.get("data-goal") == l["goal"] and e.get("data-target") == l["target"]["name"]
assert len(with_class(top, "polygon", "fov")) == 1          # the human's
assert len(with_class(top, "polygon", "region")) == len(t["regions"])
# The default frame is the one the football is first seen carried: green there.
goal = "eventually human sees robot carries football"
decided = [g["frame"] for g in t["goals"] if g["goal"] == goal][0]
assert shown == decided, (shown, decided)
ball = [e for e in sights if e.get("data-target") == "football"][0]
assert ball.get("stroke") == "#10a010", ball.attrib
# eyes: the cylinder outlined as hidden on frame 40, where the human does not see it.
eyes = svg("eyes40")
f40 = [f for f in t["frames"] if f["frame"] == 40][0]
seen = {o["object"] for s in f40["sees"] if s["path"] == ["human"] for o in s["objects"]}
hidden = {e.get("data-owner") for e in with_class(eyes, "polygon", "hidden")}
present = {s["owner"]["name"] for s in f40["shapes"] if s["owner"]["kind"] == "object"}
assert "cylinder" not in seen and "cylinder" in hidden, (seen, hidden)
assert hidden <= present - seen, (hidden, present, seen)
# timeline: one row per goal, one bar per action.
timeline = svg("timeline")
rows = [e.get("data-goal") for e in timeline.iter(NS + "g") if e.get("class") == "goal"]
assert rows == [g["goal"] for g in t["goals_declared"]], rows
bars = with_class(timeline, "rect", "action")
assert [b.get("data-action") for b in bars] == [a["action"] for a in t["actions"]]
# search: one node per sequence, coloured by its end.
search = svg("search")
nodes = [e for e in search.iter(NS + "g") if e.get("class") == "sequence"]
assert len(nodes) == len(t["search"]["sequences"])
assert sorted(e.get("data-end") for e in nodes) == sorted(s["end"] for s in t["search"]["sequences"])
svg("replay_top")
PY

# Bad traces: placed messages, exit status 2, no output file.
expect2() {
  local name=$1 pattern=$2; shift 2
  set +e
  "$selfsim" render "$@" --out "$tmp/out.svg" 2> "$tmp/err.txt"
  local status=$?
  set -e
  [ $status -eq 2 ] || fail "$name: exit $status, not 2"
  grep -q "$pattern" "$tmp/err.txt" || { cat "$tmp/err.txt"; fail "$name: message"; }
  [ ! -e "$tmp/out.svg" ] || fail "$name: an output file was written"
}
printf '{"format": "selfsim-trace",\n "version": 2,\n "frames": [1, }' > "$tmp/broken.json"
expect2 "broken JSON" "broken.json:3:" "$tmp/broken.json"
echo '{"format": "selfsim-trace", "version": 1, "frames": []}' > "$tmp/v1.json"
expect2 "version 1" "v1.json: error: at /version" "$tmp/v1.json"
python3 -c "
import json; t = json.load(open('$tmp/decoy.json')); del t['frames'][0]['shapes'][0]['position']
json.dump(t, open('$tmp/noposition.json', 'w'))"
expect2 "a shape without position" "/frames/0/shapes/0/position" "$tmp/noposition.json" --frame 1
python3 -c "
import json; t = json.load(open('$tmp/decoy.json')); t['frames'][1] = 5; t['frames'][2]['goals'] = {}
json.dump(t, open('$tmp/oddframes.json', 'w'))"
expect2 "frames of the wrong shape" "oddframes.json: error" "$tmp/oddframes.json" --view timeline
expect2 "frames of the wrong shape (top)" "oddframes.json: error" "$tmp/oddframes.json" --view top
expect2 "no search" "only \`selfsim plan --trace\`" "$tmp/simulate.json" --view search
expect2 "unknown view" "view" "$tmp/decoy.json" --view side
expect2 "no such frame" "no frame 99999" "$tmp/decoy.json" --frame 99999
expect2 "no such agent" "no eye of agent" "$tmp/decoy.json" --view eyes --agent nobody
expect2 "missing file" "cannot read" "$tmp/absent.json"
echo "trace and render: ok"
