#!/usr/bin/env bash
# docs/images/ holds what the current code draws of the decoy plan (scripts/figures.sh makes
# them again after a change that moves the plan or the drawing; review them like golden files).
set -euo pipefail
selfsim=$(realpath "$1")
cd "$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scripts/figures.sh "$selfsim" "$tmp"
for figure in decoy_top decoy_eyes decoy_timeline decoy_search; do
  cmp -s "$tmp/$figure.svg" "docs/images/$figure.svg" \
    || { echo "docs/images/$figure.svg is not what the code draws: run scripts/figures.sh"; exit 1; }
done
echo "figures current"
