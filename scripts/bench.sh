#!/usr/bin/env bash
# Builds (Release) and runs every benchmark in bench/; each reports ratios against a baseline
# measured in the same run. Run on a quiet machine: the figures are per core.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
for bench in build/bench/bench_*; do
  [ -x "$bench" ] || continue
  echo "== $(basename "$bench")"
  "$bench"
done
