#!/usr/bin/env bash
# `selfsim plan` on the competitive game: the three conditions found, their `--json` equal to the
# reviewed golden files (tests/golden/plan/, the wall time left out), each plan's tree meeting the
# same goals when `selfsim simulate` runs it, the effects checked (the cylinder ends in the goal;
# in hide and decoy the human never sees it carried, in decoy the football is seen carried),
# exit statuses 1 (not found) and 2 (bad input), and whole files only.
# With SELFSIM_APPROVE=1 it rewrites the golden files instead (review `git diff` after).
set -euo pipefail
selfsim=$1
cd "$2"
game=examples/competitive_game
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "plan: $1"; exit 1; }
field() { python3 -c "import json,sys; d=json.load(open('$1')); print($2)"; }
strip_wall() { python3 -c "import json,sys; d=json.load(open('$1')); d['stats'].pop('wall_ms'); print(json.dumps(d, indent=2))"; }

for goals in open hide decoy; do
  status=0
  "$selfsim" plan $game/scene.json $game/game.goals --goals $goals --json \
    --tree "$tmp/$goals.tree.json" --bt-xml "$tmp/$goals.xml" > "$tmp/$goals.json" || status=$?
  [ "$status" = 0 ] || fail "$goals: exit $status, expected 0 (found)"
  strip_wall "$tmp/$goals.json" > "$tmp/$goals.golden"
  if [ "${SELFSIM_APPROVE:-0}" = 1 ]; then
    cp "$tmp/$goals.golden" tests/golden/plan/$goals.json
    cp "$tmp/$goals.xml" tests/golden/plan/$goals.xml
  else
    diff -u tests/golden/plan/$goals.json "$tmp/$goals.golden" || fail "$goals: --json differs from tests/golden/plan/$goals.json"
    diff -u tests/golden/plan/$goals.xml "$tmp/$goals.xml" || fail "$goals: --bt-xml differs from tests/golden/plan/$goals.xml"
  fi
  # The XML keeps BehaviorTree.CPP 4's rules (docs/behaviour-trees.md), and --tree FILE.xml
  # writes the same text as --bt-xml.
  python3 tests/check_btcpp_xml.py "$tmp/$goals.xml" || fail "$goals: the XML breaks a BehaviorTree.CPP rule"
  [ "$(field "$tmp/$goals.json" "d['status']")" = found ] || fail "$goals: not found"
  [ "$(field "$tmp/$goals.json" "[o['region'] for o in d['final']['objects'] if o['id']=='cylinder'][0]")" = robot_goal ] \
    || fail "$goals: the cylinder does not end in robot_goal"
  [ "$(field "$tmp/$goals.json" "all(g['status']=='satisfied' for g in d['goals'])")" = True ] \
    || fail "$goals: a goal is not met"
  # The tree, run again by simulate, meets the same goals (JSON and XML) with the same frames
  # whatever --seed simulate is given: every motion action carries the seed it was checked with.
  # Seed 1 is compared with the plan; the other seeds must give the same bytes as seed 1: 2 to 100
  # (SELFSIM_SEEDS) for the JSON tree, a few for the XML one (the same tree once read, its bound
  # seeds included: tree_convert.sh checks the reading; 100 more runs would find nothing new).
  [ "$(field "$tmp/$goals.tree.json" "all(n['params'].get('seed') == '1' for n in d['root']['children'] if n['action'] in ('grab', 'navigate', 'place', 'posture'))")" = True ] \
    || fail "$goals: a motion action of the tree has no bound seed"
  for tree in "$tmp/$goals.tree.json" "$tmp/$goals.xml"; do
    seeds="$(seq 1 "${SELFSIM_SEEDS:-100}") 123456789"
    [ "$tree" = "$tmp/$goals.tree.json" ] || seeds="1 2 17 123456789"
    for seed in $seeds; do
      "$selfsim" simulate $game/scene.json "$tree" --goals $game/game.goals --goals-name $goals \
        --seed "$seed" --json > "$tmp/sim.json" || fail "$goals: simulating $tree with --seed $seed does not meet the goals"
      if [ "$seed" != 1 ]; then
        cmp -s "$tmp/sim1.json" "$tmp/sim.json" || fail "$goals: simulate --seed $seed of $tree differs from --seed 1"
        continue
      fi
      python3 - "$tmp/sim.json" "$tmp/$goals.json" <<'PY' || fail "$goals: simulate --seed $seed of $tree is not the plan"
import json, sys
sim, plan = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
frames = lambda d: [(a['action'], a['start_frame'], a['end_frame']) for a in d['actions']]
decided = lambda d: [(g['goal'], g['status'], g['frame']) for g in d['goals']]
sys.exit(0 if frames(sim) == frames(plan) and decided(sim) == decided(plan) else 1)
PY
      cp "$tmp/sim.json" "$tmp/sim1.json"
    done
  done
done
# Effects of the conditions, from the plans' re-simulation.
[ "$(field "$tmp/hide.json" "[g['status'] for g in d['goals'] if g['goal']=='never human sees robot carries cylinder'][0]")" = satisfied ] \
  || fail "hide: the human saw the cylinder carried"
[ "$(field "$tmp/decoy.json" "[g['frame'] for g in d['goals'] if g['goal']=='eventually human sees robot carries football'][0] > 0")" = True ] \
  || fail "decoy: the football was not seen carried"
[ "$(field "$tmp/decoy.json" "any(a['action']=='grab' and a['params']['object']=='football' for a in d['actions'])")" = True ] \
  || fail "decoy: the football was not taken"

# The trace of the plan's re-simulation: every frame, the plan's actions.
"$selfsim" plan $game/scene.json $game/game.goals --goals open --trace "$tmp/open.trace.json" > /dev/null
[ "$(field "$tmp/open.trace.json" "d['format'] == 'selfsim-trace' and len(d['frames']) == d['frames'][-1]['frame'] and len(d['actions']) == 3")" = True ] \
  || fail "open: the trace does not hold every frame and the plan's actions"
python3 tests/tools/validate_trace.py . "$tmp/open.trace.json" > /dev/null \
  || fail "open: the trace does not validate against docs/trace.schema.json"

# On a terminal a progress line while searching; nothing of it when stderr is not one.
if command -v script > /dev/null; then
  script -qec "$selfsim plan $game/scene.json $game/game.goals --goals hide" /dev/null \
    | tr '\r' '\n' > "$tmp/tty.txt"
  grep -q "searching: [0-9]* sequences" "$tmp/tty.txt" || fail "no progress line on a terminal"
fi
"$selfsim" plan $game/scene.json $game/game.goals --goals hide 2> "$tmp/stderr.txt" > /dev/null
[ ! -s "$tmp/stderr.txt" ] || fail "progress written to a standard error that is not a terminal"

# Same seed, same plan, byte for byte (but the wall time).
"$selfsim" plan $game/scene.json $game/game.goals --goals decoy --json > "$tmp/again.json"
[ "$(strip_wall "$tmp/again.json")" = "$(cat "$tmp/decoy.golden")" ] || fail "decoy: a second run differs"

# Not found: exit 1, the closest sequence and each goal's fate.
status=0
"$selfsim" plan $game/scene.json $game/game.goals --goals hide --max-depth 2 > "$tmp/nf.txt" || status=$?
[ "$status" = 1 ] || fail "a search too shallow for hide: exit $status, expected 1"
grep -q "not found" "$tmp/nf.txt" || fail "not found is not said"
grep -q "never human sees robot carries cylinder: broken in [1-9]" "$tmp/nf.txt" \
  || { cat "$tmp/nf.txt"; fail "the broken goal's fate is not reported"; }
grep -q "every sequence of up to 2 actions was tried" "$tmp/nf.txt" \
  || { cat "$tmp/nf.txt"; fail "an exhausted search does not say so"; }
# Goals the start already meets: the empty plan, said as such, and exit 0.
printf 'goals already { cylinder in robot_repository }\n' > "$tmp/already.goals"
"$selfsim" plan $game/scene.json "$tmp/already.goals" > "$tmp/already.txt" ||
  fail "goals already met: not found"
grep -q "found (0 actions" "$tmp/already.txt" || { cat "$tmp/already.txt"; fail "goals already met: actions planned"; }
grep -q "^  none: the start already meets every goal$" "$tmp/already.txt" || fail "the empty plan is not said"
# A search the budget stops says that it is the budget's answer, not the search's last word.
status=0
"$selfsim" plan $game/scene.json $game/game.goals --goals hide --max-sequences 3 > "$tmp/budget.txt" \
  || status=$?
[ "$status" = 1 ] || fail "hide in 3 sequences: exit $status, expected 1"
grep -q "stopped by max_sequences" "$tmp/budget.txt" || fail "the budget's stop is not said"
grep -q "budget of 3 sequences ran out before every sequence was tried" "$tmp/budget.txt" \
  || { cat "$tmp/budget.txt"; fail "the budget's stop is not explained"; }

# --concealing-headings: the search also tries the headings that hide the cylinder (more
# sequences), and finds the same decoy plan: the same actions, goals and final state.
"$selfsim" plan $game/scene.json $game/game.goals --goals decoy --concealing-headings --json \
  > "$tmp/decoy_conceal.json" || fail "decoy with --concealing-headings: not found"
same() { python3 -c "import json; a=json.load(open('$1')); b=json.load(open('$2')); print(all(a[k]==b[k] for k in ('actions','goals','final')))"; }
[ "$(same "$tmp/decoy.json" "$tmp/decoy_conceal.json")" = True ] ||
  fail "decoy with --concealing-headings: another plan than without"
[ "$(field "$tmp/decoy_conceal.json" "d['stats']['simulations'] > $(field "$tmp/decoy.json" "d['stats']['simulations']")")" = True ] ||
  fail "decoy with --concealing-headings: no more sequences tried (the headings were not offered)"

# Bad input: exit 2 with the place, and nothing written.
for args in "--goals nosuch" "--goals open --strategy bfs" "--goals open --actions grap" \
  "--goals open --relevance some"; do
  status=0
  # shellcheck disable=SC2086
  "$selfsim" plan $game/scene.json $game/game.goals $args --tree "$tmp/bad.json" 2> "$tmp/err" || status=$?
  [ "$status" = 2 ] || fail "'$args': exit $status, expected 2"
  grep -q "error" "$tmp/err" || fail "'$args': no error message"
  [ ! -e "$tmp/bad.json" ] || fail "'$args': a tree was written"
done
grep -q "^--relevance: error: unknown relevance \`some\` (one of: order, prune, off)$" "$tmp/err" ||
  { cat "$tmp/err"; fail "an unknown relevance does not list the choices"; }
# Each message names where the mistake is: the option, or the goal file and the set's line.
expect_refusal() {  # expect_refusal PATTERN ARGS...: exit 2 and stderr matching PATTERN
  local pattern=$1; shift
  status=0
  "$selfsim" plan "$@" > "$tmp/out" 2> "$tmp/err" || status=$?
  [ "$status" = 2 ] || fail "'$*': exit $status, expected 2"
  grep -qE -- "$pattern" "$tmp/err" || { cat "$tmp/err"; fail "'$*': message does not match $pattern"; }
}
expect_refusal "^--actions: error: unknown action \`grap\` .*did you mean \`grab\`" \
  $game/scene.json $game/game.goals --goals open --actions grab grap
expect_refusal "game.goals: error: the file has several goal sets; choose one with --goals \(decoy, hide, open\)$" \
  $game/scene.json $game/game.goals
expect_refusal "game.goals: error: no goal set \`nosuch\` in the file \(--goals: decoy, hide, open\)$" \
  $game/scene.json $game/game.goals --goals nosuch
printf '# nothing to plan for\ngoals empty { }\n' > "$tmp/empty.goals"
expect_refusal "empty.goals:2:7: error: goal set \`empty\` has no goals to plan for$" \
  $game/scene.json "$tmp/empty.goals"
echo ok
