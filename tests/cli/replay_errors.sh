#!/usr/bin/env bash
# Bad scripts, questions and files: one clear diagnostic with its place, exit status 2, nothing
# on standard output.
set -uo pipefail
selfsim=$1
root=$2
scene=$root/examples/false_belief/scene.json
data=$root/tests/data/events
status=0

expect_error() {  # expect_error NAME EXPECTED-FIRST-LINE ARGS...
  local name=$1 expected=$2
  shift 2
  local out err code
  out=$("$selfsim" replay "$@" 2>/tmp/replay_err.$$)
  code=$?
  err=$(head -n 1 /tmp/replay_err.$$)
  rm -f /tmp/replay_err.$$
  if [[ $code -ne 2 || -n "$out" || "$err" != "$expected" ]]; then
    echo "FAIL: $name (status $code)"
    echo "  expected: $expected"
    echo "  got:      $err"
    status=1
  fi
}

expect_error "misspelt agent" \
  "$data/unknown_agent.events:2:1: error: unknown agent \`ane\`; did you mean \`anne\`?" \
  "$scene" "$data/unknown_agent.events"
expect_error "misspelt region" \
  "$data/unknown_region.events:1:14: error: unknown region \`kitchn\`; did you mean \`kitchen\`?" \
  "$scene" "$data/unknown_region.events"
expect_error "region where an object belongs" \
  "$data/wrong_kind.events:2:13: error: \`basket\` is a region, not an object" \
  "$scene" "$data/wrong_kind.events"
expect_error "misspelt event" \
  "$data/bad_verb.events:1:7: error: unknown event \`entres\` (expected enters, exits, goes to, is in, moves, picks up, puts, opens or closes); did you mean \`enters\`?" \
  "$scene" "$data/bad_verb.events"
expect_error "question deeper than the minds" \
  "$data/too_deep.events:2:36: error: this question goes 3 minds deep, but the scene's minds go 2 deep (mind_depth)" \
  "$scene" "$data/too_deep.events"
expect_error "exit from a room not entered" \
  "$data/not_inside.events:1:1: error: \`sally\` is not in \`kitchen\` (but in \`outside\`)" \
  "$scene" "$data/not_inside.events"
expect_error "putting what is not held" \
  "$data/not_held.events:2:1: error: \`tom\` does not hold \`key\`" \
  "$scene" "$data/not_held.events"
expect_error "bad clause question" \
  "$data/bad_clause.events:2:9: error: unknown word \`belives\`; did you mean \`believes\`?" \
  "$scene" "$data/bad_clause.events"
expect_error "a bad --ask" \
  "--ask:1:10: error: unknown object or agent \`marbel\`; did you mean \`marble\`?" \
  "$scene" "$data/bad_clause_free.events" --ask "where is marbel"
expect_error "missing script" \
  "$data/nonexistent.events: error: cannot read the event script: no such file" \
  "$scene" "$data/nonexistent.events"
expect_error "bytes that are not UTF-8" \
  "$data/not_utf8.events:1:7: error: the text is not UTF-8 (byte 0xFF)" \
  "$scene" "$data/not_utf8.events"
exit $status
