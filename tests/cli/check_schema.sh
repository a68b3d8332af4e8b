#!/usr/bin/env bash
# docs/scene.schema.json accepts the example scenes and rejects structurally bad ones (needs
# python3 with jsonschema; says "skipped" without it). Name errors are the loader's, not the
# schema's, so only structural fixtures are listed as rejected.
set -euo pipefail
cd "$2"
# Debian's python3 (python3-jsonschema from scripts/setup.sh), not another one first on PATH.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
if ! "$python" -c "import jsonschema" 2>/dev/null; then
  echo "skipped: python3 jsonschema is not installed"
  exit 0
fi
"$python" - <<'PY'
import json, sys, jsonschema
schema = json.load(open("docs/scene.schema.json"))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
good = ["examples/competitive_game/scene.json", "tests/data/scenes/minimal.json"]
bad = ["bad_threshold", "missing_field", "two_placements", "unknown_agent_kind", "unknown_field",
       "unknown_shape", "wrong_type"]
failures = 0
for path in good:
    errors = list(validator.iter_errors(json.load(open(path))))
    if errors:
        print(path, "rejected:", errors[0].message); failures += 1
for name in bad:
    path = "tests/data/scenes/bad/%s.json" % name
    if not list(validator.iter_errors(json.load(open(path)))):
        print(path, "accepted"); failures += 1
sys.exit(1 if failures else 0)
PY
echo "ok"
