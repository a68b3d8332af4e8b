#!/usr/bin/env bash
# selfsim replay with people who walk like people: a walk with no way (a closed door) is an
# error at the event with exit status 2 and nothing on standard output; doors, `exits ... to`,
# `goes to` and questions about the past answer as the story says (the answers are the ones
# in the script's comments, worked out from the scene, not copied from the program).
set -uo pipefail
selfsim=$1
root=$2
data=$root/tests/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0

printf 'ann enters room\n' >"$tmp/shut.events"
out=$("$selfsim" replay "$data/people/door.json" "$tmp/shut.events" 2>"$tmp/err")
code=$?
err=$(head -n 1 "$tmp/err")
expected="$tmp/shut.events:1:1: error: no walk for \`ann\` to a place in \`room\` in \`ann enters room\`: no way there clear of walls, closed doors, bodies and people within 200000 validity checks (closed: \`room_door\`)"
if [[ $code -ne 2 || -n "$out" || "$err" != "$expected" ]]; then
  echo "FAIL: a walk with no way (status $code)"
  echo "  expected: $expected"
  echo "  got:      $err"
  status=1
fi

# Opened, the same walk goes in; the door was in the way, nothing else.
printf 'bob opens room_door\nbob goes to outside\nann enters room\n? where is ann\n' >"$tmp/open.events"
out=$("$selfsim" replay "$data/people/door.json" "$tmp/open.events")
[[ "$out" == "where is ann: room" ]] || { echo "FAIL: open door: $out"; status=1; }

out=$("$selfsim" replay "$root/examples/false_belief/scene.json" "$data/events/people_past.events")
expected="where was marble at the beginning: cupboard
where was marble when marble is in basket: basket
where did sally think marble was at line 6: basket
where did anne think sally thought marble was at 0: unknown
where does sally think marble is: basket
where is anne: garden"
if [[ "$out" != "$expected" ]]; then
  echo "FAIL: doors and the past"
  diff <(echo "$expected") <(echo "$out")
  status=1
fi

# The same replay twice: byte for byte.
again=$("$selfsim" replay "$root/examples/false_belief/scene.json" "$data/events/people_past.events" --json)
twice=$("$selfsim" replay "$root/examples/false_belief/scene.json" "$data/events/people_past.events" --json)
[[ "$again" == "$twice" ]] || { echo "FAIL: two replays differ"; status=1; }

# A question about a moment the script has not reached, placed at the moment.
printf '? where was marble when anne moves marble to box\n' >"$tmp/early.events"
out=$("$selfsim" replay "$root/examples/false_belief/scene.json" "$tmp/early.events" 2>"$tmp/err")
code=$?
err=$(head -n 1 "$tmp/err")
expected="$tmp/early.events:1:20: error: no event \`anne moves marble to box\` comes before this question"
if [[ $code -ne 2 || -n "$out" || "$err" != "$expected" ]]; then
  echo "FAIL: a moment not reached (status $code): $err"
  status=1
fi
exit $status
