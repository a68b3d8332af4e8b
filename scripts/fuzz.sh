#!/usr/bin/env bash
# Fuzzes the input readers with libFuzzer under ASan+UBSan:
#   scripts/fuzz.sh [SECONDS] [TARGET...]
# TARGET is goal_parser, event_script, scene, tree, urdf or mesh (default: all six), each run for SECONDS
# (default 60). Needs the sanitizer build in build-asan/ (configured here if missing, as
# scripts/test.sh does). Each corpus starts from the shipped examples and the test inputs. A
# finding is left as build-asan/fuzz/TARGET/crash-* (or leak-*, timeout-*) and the script fails:
# fix the bug, then make the input a test case (a golden error case for the goal parser:
# tests/golden/dsl/ and scripts/approve-golden.sh; an event script, scene, tree, URDF or mesh under
# tests/data/).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(goal_parser event_script scene tree urdf mesh)
build_dir=${SELFSIM_ASAN_DIR:-build-asan}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DSELFSIM_SANITIZE=ON -DSELFSIM_UNIT_TESTS_ONLY=ON \
    -DSELFSIM_BUILD_FUZZ=ON >/dev/null
fi

for target in "${targets[@]}"; do
  case $target in
    goal_parser) seeds=(tests/golden/dsl/*.goals examples/*/*.goals); dict=fuzz/goals.dict
      max_len=4096; timeout=10 ;;
    # An event script runs in the false-belief world for a few frames (the fuzzer's budget).
    event_script) seeds=(examples/false_belief/*.events tests/data/events/*.events)
      dict=fuzz/events.dict; max_len=1024; timeout=60 ;;
    scene) seeds=(examples/*/scene*.json tests/data/scenes/*.json tests/data/scenes/bad/*.json)
      dict=fuzz/scene.dict; max_len=8192; timeout=20 ;;
    tree) seeds=(examples/*/trees/*.json examples/*/trees/*.xml tests/data/trees/*.json
      tests/data/trees/*.xml tests/data/trees/*/*.xml)
      dict=fuzz/tree.dict; max_len=8192; timeout=20 ;;
    urdf) seeds=(robots/*/*.urdf tests/data/robots/*/urdf/*.urdf tests/data/scenes/bad/*.urdf); dict=fuzz/urdf.dict
      max_len=16384; timeout=20 ;;  # the shipped robot is 9,077 bytes: whole in the corpus
    # Mesh files (STL, COLLADA, OBJ) through Assimp; the first byte picks the extension.
    mesh) seeds=(tests/data/robots/*/meshes/*); dict=fuzz/mesh.dict; max_len=8192; timeout=20 ;;
    *) echo "fuzz: unknown target '$target' (goal_parser, event_script, scene, tree, urdf, mesh)" >&2
      exit 2 ;;
  esac
  cmake --build "$build_dir" -j2 --target "fuzz_$target"
  work="$root/$build_dir/fuzz/$target"
  rm -rf "$work/scenes"
  mkdir -p "$work/corpus"
  for seed in "${seeds[@]}"; do cp "$seed" "$work/corpus/${seed//\//_}"; done
  # fuzz_scene writes each input to scenes/fuzz/scene.json: "../../robots" must resolve.
  ln -sfn "$root/robots" "$work/robots"
  echo "== fuzzing $target for $seconds s"
  (
    cd "$work"
    # -max_len: inputs are small; longer ones only slow the search. -timeout: a hang is a bug.
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$root/$build_dir/fuzz/fuzz_$target" corpus -dict="$root/$dict" \
      -max_total_time="$seconds" -max_len="$max_len" -timeout="$timeout" -rss_limit_mb=2048 \
      -print_final_stats=1 2>fuzz.log
  ) || {
    tail -40 "$work/fuzz.log"
    echo "fuzz: $target failed; the input is in $work/crash-* (or leak-*/timeout-*)" >&2
    exit 1
  }
  grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "$work/fuzz.log" | tail -2 || true
  echo "fuzz: $target: no finding in $seconds s"
done
