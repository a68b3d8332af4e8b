#!/usr/bin/env bash
# Fuzzes the goal parser for N seconds (default 60) with libFuzzer under ASan+UBSan; needs the
# sanitizer build in build-asan/ (scripts/test.sh configures it). The corpus starts from the
# golden inputs; a finding is left as build-asan/fuzz/crash-* and the script fails: turn it into
# a golden error case (tests/golden/dsl/, scripts/approve-golden.sh) once the parser is fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${1:-60}
build_dir=${SELFSIM_ASAN_DIR:-build-asan}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DSELFSIM_SANITIZE=ON -DSELFSIM_UNIT_TESTS_ONLY=ON \
    -DSELFSIM_BUILD_FUZZ=ON >/dev/null
fi
cmake --build "$build_dir" -j2 --target fuzz_goal_parser
work="$build_dir/fuzz"
mkdir -p "$work/corpus"
cp tests/golden/dsl/*.goals "$work/corpus/"
cp examples/competitive_game/game.goals "$work/corpus/"
cd "$work"
# -max_len: goal files are small; longer inputs only slow the search. -timeout: a hang is a bug.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ../fuzz/fuzz_goal_parser corpus -dict="$root/fuzz/goals.dict" -max_total_time="$seconds" \
  -max_len=4096 -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 2>fuzz.log || {
  tail -40 fuzz.log
  echo "fuzz: the goal parser failed; the input is in $work/crash-* (or leak-*/timeout-*)" >&2
  exit 1
}
grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" fuzz.log | tail -2 || true
echo "fuzz: no finding in $seconds s"
