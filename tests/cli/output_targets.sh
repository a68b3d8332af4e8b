#!/usr/bin/env bash
# Every output writer (`simulate --trace`, `plan --tree`, `--bt-xml`, `--trace`) refuses a target
# that is not a regular file or absent (a pipe, a device, a symbolic link, a directory) with exit
# status 2 and a message naming it, leaves it as it was, never writes through a link standing at
# its temporary name, replaces a regular file whole, and leaves no temporary file behind, not
# even when interrupted (SIGINT, SIGTERM) in the middle of a trace.
set -euo pipefail
selfsim=$1
cd "$2"
game=examples/competitive_game
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "output targets: $1"; exit 1; }

# The writers, each as a command line with OUT where its file goes.
writers=(
  "simulate $game/scene.json $game/trees/carry_open.json --max-frames 30 --trace OUT"
  "plan $game/scene.json $game/game.goals --goals open --tree OUT"
  "plan $game/scene.json $game/game.goals --goals open --bt-xml OUT"
  "plan $game/scene.json $game/game.goals --goals open --trace OUT"
)

run_writer() {  # run_writer WRITER OUT: runs it with its output at OUT; sets $status
  local command=${1//OUT/$2}
  set +e
  # shellcheck disable=SC2086
  "$selfsim" $command > "$tmp/stdout" 2> "$tmp/stderr"
  status=$?
  set -e
}

no_temporaries() {  # no_temporaries DIR WHAT
  if ls -a "$1" | grep -q "tmp-selfsim"; then fail "$2: a temporary file was left: $(ls -a "$1")"; fi
}

mkfifo "$tmp/fifo"
mkdir "$tmp/folder"
echo "keep me" > "$tmp/victim"
ln -s "$tmp/victim" "$tmp/link"

for writer in "${writers[@]}"; do
  what=${writer%% *}:${writer##*--}
  # A pipe: refused, not opened (opening a FIFO for writing would hang), still a pipe.
  run_writer "$writer" "$tmp/fifo"
  [ "$status" = 2 ] || fail "$what: a FIFO target gave exit $status, wanted 2"
  grep -q "fifo: error: cannot write the file: it is a pipe" "$tmp/stderr" \
    || fail "$what: FIFO message: $(cat "$tmp/stderr")"
  [ -p "$tmp/fifo" ] || fail "$what: the FIFO was replaced"
  # A device: /dev/null stays the device (the check runs before any rename could replace it).
  run_writer "$writer" /dev/null
  [ "$status" = 2 ] || fail "$what: /dev/null gave exit $status, wanted 2"
  grep -q "/dev/null: error: cannot write the file: it is a device" "$tmp/stderr" \
    || fail "$what: device message: $(cat "$tmp/stderr")"
  [ -c /dev/null ] || fail "$what: /dev/null is no longer a device"
  # A symbolic link is not followed, nor replaced.
  run_writer "$writer" "$tmp/link"
  [ "$status" = 2 ] || fail "$what: a symbolic link gave exit $status, wanted 2"
  grep -q "link: error: cannot write the file: it is a symbolic link" "$tmp/stderr" \
    || fail "$what: link message: $(cat "$tmp/stderr")"
  [ -L "$tmp/link" ] && [ "$(cat "$tmp/victim")" = "keep me" ] || fail "$what: the link was followed"
  run_writer "$writer" "$tmp/folder"
  [ "$status" = 2 ] && grep -q "it is a directory" "$tmp/stderr" || fail "$what: a directory target"
  no_temporaries "$tmp" "$what"

  # A link standing at the temporary name (planted before the run): its target is untouched,
  # the output is written whole through a temporary of its own, and the link stays.
  rm -f "$tmp/out"
  ln -sfn "$tmp/victim" "$tmp/out.tmp-selfsim"
  run_writer "$writer" "$tmp/out"
  [ "$status" = 0 ] || [ "$status" = 1 ] || fail "$what: exit $status with a planted link: $(cat "$tmp/stderr")"
  [ "$(cat "$tmp/victim")" = "keep me" ] || fail "$what: wrote through the planted link"
  [ -L "$tmp/out.tmp-selfsim" ] || fail "$what: the planted link was removed"
  [ -f "$tmp/out" ] && [ ! -L "$tmp/out" ] && [ -s "$tmp/out" ] || fail "$what: no output file"
  rm -f "$tmp/out.tmp-selfsim"
  # A regular file is replaced whole, keeping its permissions.
  echo "old" > "$tmp/out"
  chmod 640 "$tmp/out"
  run_writer "$writer" "$tmp/out"
  [ "$status" = 0 ] || [ "$status" = 1 ] || fail "$what: exit $status over a regular file"
  [ "$(cat "$tmp/out")" != old ] || fail "$what: the old file was not replaced"
  [ "$(stat -c %a "$tmp/out")" = 640 ] || fail "$what: the permissions changed to $(stat -c %a "$tmp/out")"
  no_temporaries "$tmp" "$what"
  if [ "${writer##*--}" = "trace OUT" ]; then  # what was written is a valid trace
    python3 tests/tools/validate_trace.py . "$tmp/out" > /dev/null || fail "$what: not a valid trace"
  fi
done

# Interrupted while the trace is written: no trace, no temporary; an old trace stays as it was.
cat > "$tmp/long.json" <<'TREE'
{"root": {"type": "Action", "action": "wait", "params": {"seconds": "100000"}}}
TREE
set -m  # background jobs get SIGINT as a terminal would give it (not ignored)
for signal in INT TERM; do
  mkdir -p "$tmp/run"
  echo "old trace" > "$tmp/run/trace.json"
  "$selfsim" simulate $game/scene.json "$tmp/long.json" --max-frames 100000000 \
    --trace "$tmp/run/trace.json" > /dev/null 2>&1 &
  pid=$!
  for _ in $(seq 100); do  # until the temporary file has grown (frames are being written)
    [ -s "$tmp/run/trace.json.tmp-selfsim" ] && break
    sleep 0.1
  done
  [ -s "$tmp/run/trace.json.tmp-selfsim" ] || { kill -KILL $pid; fail "$signal: no trace was written"; }
  kill -$signal $pid
  set +e
  wait $pid
  status=$?
  set -e
  [ "$status" -gt 128 ] || fail "$signal: exit $status, wanted death by the signal"
  [ "$(cat "$tmp/run/trace.json")" = "old trace" ] || fail "$signal: the old trace was changed"
  no_temporaries "$tmp/run" "$signal"
done
echo "output targets: ok"
