#!/usr/bin/env bash
# Configures and builds selfsim in Release into build/ (or $SELFSIM_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${SELFSIM_BUILD_DIR:-build}
# ccache, when installed (scripts/setup.sh installs it), keeps objects between builds and
# clones: paths under the checkout are hashed relative to it. SELFSIM_NO_CCACHE=1 turns it off.
launcher=()
if [ -z "${SELFSIM_NO_CCACHE:-}" ] && command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(pwd)}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
cmake --build "$build_dir" -j2
