#!/usr/bin/env bash
# --ask questions are answered after the script's events, and --json prints {question, answer}.
set -euo pipefail
selfsim=$1
root=$2
dir=$root/examples/false_belief
out=$("$selfsim" replay "$dir/scene.json" "$dir/sally_anne.events" --json \
  --ask "where does sally think marble is" --ask "? tom sees marble" --ask "where is apple")
python3 - "$out" <<'PY'
import json, sys
answers = json.loads(sys.argv[1])
assert all(set(a) == {"question", "answer"} for a in answers), answers
assert len(answers) == 12, len(answers)
assert answers[1] == {"question": "where does sally think marble is", "answer": "basket"}, answers[1]
assert answers[-3] == {"question": "where does sally think marble is", "answer": "basket"}
assert answers[-2] == {"question": "tom sees marble", "answer": "no"}  # tom is outside
assert answers[-1] == {"question": "where is apple", "answer": "bucket"}
PY
# An empty script: the questions are asked of the initial world, where nobody has seen anything.
empty=$(mktemp)
trap 'rm -f "$empty"' EXIT
out=$("$selfsim" replay "$dir/scene.json" "$empty" --ask "where is marble" \
  --ask "where does sally think marble is")
[[ "$out" == "where is marble: cupboard
where does sally think marble is: unknown" ]] || { echo "FAIL: empty script: $out"; exit 1; }
