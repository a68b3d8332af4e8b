#!/usr/bin/env bash
# `selfsim plan --events` on examples/cooperative: the story is replayed first (the human's false
# belief from geometry), the plan found from where it ends is printed, exit 0. Bad --events input
# gives one diagnostic with its place and exit 2, nothing on standard output.
set -uo pipefail
selfsim=$1
cd "$2"
coop=examples/cooperative
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0

out=$("$selfsim" plan $coop/scene.json $coop/cooperative.goals --events $coop/story.events \
  --max-sequences 50 2>"$tmp/err")
code=$?
if [[ $code -ne 0 ]]; then
  echo "FAIL: plan from the story (status $code)"; cat "$tmp/err"; echo "$out"; status=1
fi
for line in "plan truth in $coop/scene.json: found" "actions:" \
  "finally human knows cup in shelf: met"; do
  grep -qF -- "$line" <<<"$out" || { echo "FAIL: no '$line' in:"; echo "$out"; status=1; }
done
# At least one action, and it starts after the story's frames, not at 0 s.
first=$(sed -n '/^actions:/{n;p;}' <<<"$out")
[[ "$first" =~ ^\ +([0-9.]+)\ s\ \.\. ]] || { echo "FAIL: no action after 'actions:'"; status=1; }
[[ "${BASH_REMATCH[1]:-0}" != 0.0* ]] || { echo "FAIL: the plan starts at 0 s: $first"; status=1; }

# Without --events the plan starts from the scene's initial state (the cup on the table), as
# before: found or not (exit 0 or 1), it is no input error.
"$selfsim" plan $coop/scene.json $coop/cooperative.goals --max-sequences 5 --max-depth 1 \
  >/dev/null 2>&1
code=$?
[[ $code -le 1 ]] || { echo "FAIL: plan without --events exited $code"; status=1; }

expect_error() {  # expect_error NAME EXPECTED-FIRST-LINE EVENTS-FILE [SCENE]
  local name=$1 expected=$2 events=$3 scene=${4:-$coop/scene.json}
  local out err code
  out=$("$selfsim" plan "$scene" $coop/cooperative.goals --events "$events" 2>"$tmp/err")
  code=$?
  err=$(head -n 1 "$tmp/err")
  if [[ $code -ne 2 || -n "$out" || "$err" != "$expected" ]]; then
    echo "FAIL: $name (status $code)"
    echo "  expected: $expected"
    echo "  got:      $err"
    status=1
  fi
}

data=tests/data/events
expect_error "misspelt event" \
  "$data/bad_verb.events:1:7: error: unknown event \`entres\` (expected enters, exits, goes to, is in, moves, picks up, puts, opens or closes); did you mean \`enters\`?" \
  $data/bad_verb.events
printf 'robot moves cup to box\n? where does humn think cup is\n' >"$tmp/question.events"
expect_error "misspelt name in a question (questions are checked, not printed)" \
  "$tmp/question.events:2:14: error: unknown agent \`humn\`; did you mean \`human\`?" \
  "$tmp/question.events"
printf 'human exits room\nhuman exits room\n' >"$tmp/twice.events"
expect_error "an event that cannot happen" \
  "$tmp/twice.events:2:1: error: \`human\` is not in \`room\` (but in no region)" "$tmp/twice.events"
expect_error "no such file" \
  "$tmp/none.events: error: cannot read the event script: no such file" "$tmp/none.events"
# A scene whose root is not the robot: the observer's root mind would not be the robot's.
mkdir -p "$tmp/examples/cooperative"
ln -s "$PWD/robots" "$tmp/robots"
sed 's/, "root_agent": "robot"//' $coop/scene.json >"$tmp/examples/cooperative/scene.json"
expect_error "a scene without the robot as root agent" \
  "$tmp/examples/cooperative/scene.json: error: at /settings/root_agent: --events replays the story as the robot saw it, so the scene's root_agent must be the acting robot \`robot\` (it has none: the observer would be all-seeing)" \
  $coop/story.events "$tmp/examples/cooperative/scene.json"
exit $status
