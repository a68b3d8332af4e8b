#!/usr/bin/env bash
# `--plugin LIB.so` on simulate and plan: the custom_action example's plugin brings its `wave`
# action to the command line; bad plugins are refused with the library named and exit status 2.
#   plugins.sh SELFSIM SOURCE_DIR WAVE_PLUGIN NO_ENTRY WRONG_ABI THROWS TAKEN_NAME
set -euo pipefail
selfsim=$1
cd "$2"
wave=$3 no_entry=$4 wrong_abi=$5 throws=$6 taken_name=$7
game=examples/competitive_game
tree=examples/custom_action/wave.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

expect_error() {  # expect_error PATTERN COMMAND ARGS...: exit 2, stderr matching, no stdout
  local pattern=$1; shift
  set +e
  "$selfsim" "$@" > "$tmp/out" 2> "$tmp/err"
  local status=$?
  set -e
  if [ $status -ne 2 ]; then echo "exit $status (wanted 2) for: $*"; cat "$tmp/err"; exit 1; fi
  if ! grep -qE -- "$pattern" "$tmp/err"; then
    echo "message for '$*' does not match '$pattern':"; cat "$tmp/err"; exit 1
  fi
  if [ -s "$tmp/out" ]; then echo "output on error for: $*"; exit 1; fi
}

# Without the plugin the tree's action is unknown; with it the tree runs and waves.
expect_error "unknown action \`wave\`" simulate $game/scene.json $tree
"$selfsim" simulate $game/scene.json $tree --plugin "$wave" > "$tmp/out"
grep -qE "wave hand=right seed=1 times=2: success" "$tmp/out" || { cat "$tmp/out"; exit 1; }
grep -q "^simulate .*: success" "$tmp/out" || { cat "$tmp/out"; exit 1; }
echo "ok: simulate --plugin runs the plugin's action in the tree"

# plan takes plugins too: the plugin's action is one more the search may try.
"$selfsim" plan $game/scene.json $game/game.goals --goals open --plugin "$wave" \
  --tree "$tmp/open.json" > "$tmp/out"
grep -q "found" "$tmp/out" || { cat "$tmp/out"; exit 1; }
"$selfsim" simulate $game/scene.json "$tmp/open.json" --plugin "$wave" > /dev/null
echo "ok: plan --plugin finds the plan"

# Bad plugins: the library named, what is wrong said, exit 2, nothing printed on stdout.
printf 'not a library\n' > "$tmp/text.so"
expect_error "^$tmp/none.so: error: cannot load the plugin: no such file" \
  simulate $game/scene.json $tree --plugin "$tmp/none.so"
expect_error "^$tmp/text.so: error: cannot load the plugin: .*(invalid ELF|too short|file)" \
  simulate $game/scene.json $tree --plugin "$tmp/text.so"
expect_error "^$no_entry: error: not a selfsim plugin: it exports no \`selfsim_register_actions\`" \
  simulate $game/scene.json $tree --plugin "$no_entry"
expect_error "^$wrong_abi: error: the plugin was built for selfsim plugin ABI [0-9]+, this selfsim loads ABI [0-9]+" \
  plan $game/scene.json $game/game.goals --goals open --plugin "$wrong_abi"
expect_error "^$throws: error: the plugin failed while registering its actions: the plugin's settings file is missing" \
  simulate $game/scene.json $tree --plugin "$throws"
expect_error "^$taken_name: error: the plugin registers the action \`wait\`, which is already registered" \
  simulate $game/scene.json $tree --plugin "$taken_name"
expect_error "^$wave: error: the plugin registers the action \`wave\`, which is already registered" \
  simulate $game/scene.json $tree --plugin "$wave" --plugin "$wave"
# The first plugin loads, the second fails: the command stops at the second, naming it.
expect_error "^$throws: error:" simulate $game/scene.json $tree --plugin "$wave" --plugin "$throws"
expect_error "plugin.*must not be empty|--plugin" simulate $game/scene.json $tree --plugin ""
echo "ok: bad plugins refused, each named"
echo "plugins: all passed"
