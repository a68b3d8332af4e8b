#!/usr/bin/env bash
# Sets up and runs the whole test suite: Release build and every ctest test, the installed
# package from a consumer project, the unit tests again under ASan+UBSan, and the fuzzers.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
root=$(pwd)

echo "== Release build and ctest (the browser test of the viewer too: label browser)"
scripts/build.sh
ctest --test-dir build --output-on-failure -j2

echo "== install and consume with find_package(selfsim)"
rm -rf build/prefix build/consumer
cmake --install build --prefix build/prefix >/dev/null
cmake -S tests/consumer -B build/consumer -G Ninja -DCMAKE_PREFIX_PATH="$root/build/prefix" >/dev/null
cmake --build build/consumer -j2
build/consumer/consumer "$root/examples/competitive_game/game.goals"

echo "== the embedding example (examples/embed) against the installed package"
rm -rf build/embed
cmake -S examples/embed -B build/embed -G Ninja -DCMAKE_PREFIX_PATH="$root/build/prefix" >/dev/null
cmake --build build/embed -j2
build/embed/embed "$root/examples/false_belief/scene.json" "$root/examples/competitive_game"

echo "== unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (clang)"
launcher=()
if [ -z "${SELFSIM_NO_CCACHE:-}" ] && command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DSELFSIM_SANITIZE=ON -DSELFSIM_UNIT_TESTS_ONLY=ON \
  -DSELFSIM_BUILD_FUZZ=ON "${launcher[@]}" >/dev/null
cmake --build build-asan -j2
# The search's scenario tests (whole searches on scene variants, tests/actions/
# test_search_scenarios.cpp) run in the Release suite above; under the sanitizers they would
# take many minutes, and test_search.cpp covers the same code there.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j2 -L unit -E "scenario:"

echo "== fuzzing: the goal parser, then event scripts, scenes, behaviour trees, URDF robots and meshes"
scripts/fuzz.sh "${SELFSIM_FUZZ_SECONDS:-40}" goal_parser
# 15 s each (a minute for the four), so that CI keeps within its time with the browser test.
scripts/fuzz.sh "${SELFSIM_FUZZ_SECONDS_OTHERS:-15}" event_script scene tree urdf
# The mesh reader (Assimp for STL and COLLADA, our own for OBJ) for 10 s.
scripts/fuzz.sh "${SELFSIM_FUZZ_SECONDS_MESH:-10}" mesh
