#!/usr/bin/env bash
# `selfsim convert` and the BehaviorTree.CPP XML selfsim writes: the shipped trees' XML is their
# JSON converted (golden files, reviewed), converts back to the same JSON, every written XML keeps
# the rules BehaviorTree.CPP 4.x applies (tests/check_btcpp_xml.py, which must also refuse each
# file of tests/data/trees/btcpp_refused/), a tree BehaviorTree.CPP would refuse is refused with
# exit 2 before anything is written, and `plan --tree FILE.xml` writes the plan's XML.
set -euo pipefail
selfsim=$1
cd "$2"
game=examples/competitive_game
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "tree convert: $1"; exit 1; }

for json in $game/trees/*.json; do
  xml=${json%.json}.xml
  "$selfsim" convert "$json" --to xml --out "$tmp/tree.xml"
  diff -u "$xml" "$tmp/tree.xml" || fail "$json as XML differs from $xml"
  # The shipped JSON is laid out by hand: compared in the writer's layout.
  "$selfsim" convert "$json" --to json > "$tmp/expected.json"
  "$selfsim" convert "$xml" --to json > "$tmp/tree.json"
  diff -u "$tmp/expected.json" "$tmp/tree.json" || fail "$xml as JSON differs from $json"
done

python3 tests/check_btcpp_xml.py $game/trees/*.xml tests/golden/plan/*.xml \
  tests/data/trees/every_node.xml || fail "a written XML breaks a BehaviorTree.CPP rule"
python3 tests/check_btcpp_xml.py --refuse tests/data/trees/btcpp_refused/*.xml \
  || fail "the checker lets a file BehaviorTree.CPP refuses pass"

# Refused before writing: the old contents of --out stay, and nothing goes to standard output.
refused() {  # refused TREE_JSON MESSAGE
  echo "$1" > "$tmp/bad.json"
  echo "keep me" > "$tmp/out.xml"
  status=0
  "$selfsim" convert "$tmp/bad.json" --to xml --out "$tmp/out.xml" > "$tmp/stdout" 2> "$tmp/err" \
    || status=$?
  [ "$status" = 2 ] || fail "$1: exit $status, wanted 2"
  grep -qF "$2" "$tmp/err" || fail "$1: message $(cat "$tmp/err"), wanted $2"
  [ "$(cat "$tmp/out.xml")" = "keep me" ] || fail "$1: the output file was changed"
  [ ! -s "$tmp/stdout" ] || fail "$1: something was printed"
  ls "$tmp" | grep -q tmp-selfsim && fail "$1: a temporary file was left" || true
}
wait='{"type": "Action", "action": "wait", "params": {"seconds": "1"}}'
refused "{\"id\": \"my tree\", \"root\": $wait}" \
  "bad.json: error: at /id: cannot write the tree as BehaviorTree.CPP 4 XML, which would refuse it: the tree id \`my tree\` is not a valid BehaviorTree ID: it holds a space"
refused "{\"id\": \"grab\", \"root\": $wait}" \
  "the tree id \`grab\` is the name of a node type (a BehaviorTree ID may not be one)"
refused "{\"id\": \"Root\", \"root\": $wait}" "\`Root\` is reserved"
refused '{"id": "t", "root": null}' "at /root: cannot write the tree as BehaviorTree.CPP 4 XML"
# Bad input and a bad --to are exit 2.
status=0
"$selfsim" convert $game/trees/carry_open.json --to yaml 2> "$tmp/err" || status=$?
[ "$status" = 2 ] || fail "--to yaml: exit $status, wanted 2"
status=0
"$selfsim" convert $game/scene.json --to xml 2> "$tmp/err" || status=$?
[ "$status" = 2 ] || fail "a scene as a tree: exit $status, wanted 2"

# plan --tree FILE.xml writes the same XML as --bt-xml (the golden plan of `open`).
"$selfsim" plan $game/scene.json $game/game.goals --goals open --tree "$tmp/open.xml" > /dev/null
diff -u tests/golden/plan/open.xml "$tmp/open.xml" || fail "plan --tree open.xml differs"
echo ok
