#!/usr/bin/env bash
# Memory does not grow with what a user asks for: a long trace is streamed to its file (peak
# memory nearly the same for 300 and 1,500 frames); the goal parser keeps no token list, no copy
# of the lines and no path per attitude (blank lines and comments cost nearly nothing, deep
# attitudes no more per byte than shallow ones), and `parse --json` writes a goal at a time;
# a goal file too large for the memory given is refused with exit status 2 naming it.
# Peak resident memory of each run is read with getrusage (counted pages, not time).
set -euo pipefail
selfsim=$1
cd "$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export SELFSIM=$selfsim TMP=$tmp
python3 - <<'PY'
import os, resource, subprocess, sys

selfsim, tmp = os.environ["SELFSIM"], os.environ["TMP"]
game = "examples/competitive_game"

def peak_rss(args):
    """Peak resident bytes of one run of selfsim ARGS (a fresh child measured alone)."""
    probe = ("import resource,subprocess,sys;"
             "r=subprocess.run(sys.argv[1:],stdout=subprocess.DEVNULL,stderr=subprocess.PIPE);"
             "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    out = subprocess.run([sys.executable, "-c", probe, selfsim] + args,
                         capture_output=True, text=True, check=True).stdout.split()
    if out[0] not in ("0", "1"):
        sys.exit(f"memory: selfsim {' '.join(args)} exited {out[0]}")
    return int(out[1]) * 1024

failed = False
def check(ok, message):
    global failed
    print(("ok: " if ok else "FAILED: ") + message)
    failed |= not ok

# A trace of 300 frames and one of 1,500: the second may not need more than 10 MB more (a
# trace kept in memory needs tens of KB a frame: about 50 MB more).
with open(f"{tmp}/wait.json", "w") as tree:
    tree.write('{"root": {"type": "Action", "action": "wait", "params": {"seconds": "1000"}}}')
peaks = {}
for frames in (300, 1500):
    peaks[frames] = peak_rss(["simulate", f"{game}/scene.json", f"{tmp}/wait.json",
                              "--max-frames", str(frames), "--trace", f"{tmp}/trace.json"])
    if frames == 300:  # the streamed trace is a valid one (docs/trace.schema.json)
        valid = subprocess.run(["python3", "tests/tools/validate_trace.py", ".", f"{tmp}/trace.json"],
                               stdout=subprocess.DEVNULL)
        check(valid.returncode == 0, "trace: the streamed trace of 300 frames is valid")
growth = peaks[1500] - peaks[300]
size = os.path.getsize(f"{tmp}/trace.json")
check(growth < 10e6, f"trace: 1,200 more frames ({size // 1500} bytes each in the file) took "
      f"{growth / 1e6:.1f} MB more memory (limit 10)")

# Goal files of about 1 MB, each of one shape, against a one-line file.
shapes = {
    "the shipped game goals": open(f"{game}/game.goals").read(),
    "short facts": "goals g {\n" + "cylinder in robot_goal\n" * 200 + "}\n",
    "blank lines and comments": "goals g {\n" + "\n# a comment\n" * 300 + " a in b }\n",
    "parenthesised line ends": "goals g { (" + "\n" * 2000 + "a in b) }\n",
    "attitudes 15 deep": "goals g {\n" + ("human knows " * 15 + "a in b\n") * 30 + "}\n",
    "attitudes 150 deep": "goals g {\n" + ("human knows " * 150 + "a in b\n") * 3 + "}\n",
}
with open(f"{tmp}/one.goals", "w") as small:
    small.write("goals g { a in b }\n")
base = {json: peak_rss(["parse"] + (["--json"] if json else []) + [f"{tmp}/one.goals"])
        for json in (False, True)}
per_byte = {}
for name, unit in shapes.items():
    copies = 1_000_000 // len(unit) + 1
    with open(f"{tmp}/big.goals", "w") as big:
        for i in range(copies):  # goal sets renamed: names are unique in a file
            big.write(unit.replace("goals ", f"goals s{i}_"))
    size = os.path.getsize(f"{tmp}/big.goals")
    for json in (False, True):
        peak = peak_rss(["parse"] + (["--json"] if json else []) + [f"{tmp}/big.goals"])
        per_byte[name, json] = (peak - base[json]) / size
        print(f"parse{' --json' if json else ''}: {name}, {size / 1e6:.1f} MB: "
              f"{per_byte[name, json]:.1f} bytes of memory per input byte")
# What carries no meaning costs no memory: no token list, no copy of the lines.
for name in ("blank lines and comments", "parenthesised line ends"):
    check(per_byte[name, False] < 20, f"parse: {name} under 20 bytes per input byte")
# An attitude's path is not stored with it: ten times deeper is not ten times more per byte.
check(per_byte["attitudes 150 deep", False] < 1.5 * per_byte["attitudes 15 deep", False],
      "parse: attitudes 150 deep take no more per byte than 15 deep (within 1.5x)")
# The JSON is written a goal at a time: it needs little more than the tree it prints.
for name in shapes:
    check(per_byte[name, True] < per_byte[name, False] + 10,
          f"parse --json: {name} within 10 bytes per input byte of parse")
sys.exit(1 if failed else 0)
PY

# Out of memory: a goal file that does not fit in the memory given (ulimit -v: the smallest
# limit a one-line file parses under, plus 64 MB) is refused with exit 2, naming the file.
printf 'goals g { a in b }\n' > "$tmp/one.goals"
limit=0
for mb in $(seq 128 64 2048); do
  if (ulimit -v $((mb * 1024)); "$selfsim" parse "$tmp/one.goals" > /dev/null 2>&1); then
    limit=$(((mb + 64) * 1024))
    break
  fi
done
[ "$limit" -gt 0 ] || { echo "memory: selfsim parse does not run under 2 GB of address space"; exit 1; }
python3 -c "
import sys
with open(sys.argv[1], 'w') as f:
    for i in range(600000): f.write('goals s%d { human knows robot knows cylinder in robot_goal }\n' % i)
" "$tmp/huge.goals"
set +e
(ulimit -v "$limit"; exec "$selfsim" parse --json "$tmp/huge.goals") > /dev/null 2> "$tmp/err"
status=$?
set -e
[ "$status" = 2 ] || { echo "memory: out of memory gave exit $status, wanted 2:"; cat "$tmp/err"; exit 1; }
grep -q "huge.goals: error: out of memory while parsing the goal file" "$tmp/err" \
  || { echo "memory: out-of-memory message:"; cat "$tmp/err"; exit 1; }
echo "ok: out of memory: exit 2, $(cat "$tmp/err")"
