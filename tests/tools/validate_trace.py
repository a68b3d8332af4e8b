#!/usr/bin/env python3
"""Validates selfsim traces against docs/trace.schema.json, and checks what the schema cannot
say: frames in order, ids and parents of the search's sequences, sight lines' verdicts
consistent. Usage: validate_trace.py SOURCE_DIR TRACE... ; exit 1 on the first bad trace."""
import json
import sys

try:
    import jsonschema
except ImportError:  # python3-jsonschema comes from scripts/setup.sh: without it, fail
    print("validate_trace: python3 jsonschema is missing (scripts/setup.sh installs it)")
    sys.exit(1)


def consistency(trace):
    """Problems the schema does not catch, as a list of messages."""
    problems = []
    numbers = [frame["frame"] for frame in trace["frames"]]
    if numbers != sorted(set(numbers)):
        problems.append("frames are not in increasing order")
    if trace["frames"] and "shapes" not in trace["frames"][0]:
        problems.append("the first frame has no shapes")
    if trace["frames"] and "shapes" not in trace["frames"][-1]:
        problems.append("the last frame has no shapes")
    declared = [g["goal"] for g in trace.get("goals_declared", [])]
    for frame in trace["frames"]:
        if declared and [g["goal"] for g in frame["goals"]] != declared:
            problems.append("frame %d: goals differ from goals_declared" % frame["frame"])
        for line in frame["sight_lines"]:
            if line["goal"] not in declared:
                problems.append("frame %d: a sight line of an undeclared goal" % frame["frame"])
            if line["visible"] != line["seen"]:
                problems.append("frame %d: a sight line's verdict is not the percept's"
                                % frame["frame"])
            if (line["blocked_at"] is None) != (line["blocker"] is None):
                problems.append("frame %d: blocked_at without blocker" % frame["frame"])
            if line["visible"] and (not line["in_view"] or line["blocker"] is not None):
                problems.append("frame %d: a visible line out of view or blocked" % frame["frame"])
    search = trace.get("search")
    if trace["kind"] == "plan" and search is None:
        problems.append("a plan's trace without its search")
    if search is not None:
        ids = [s["id"] for s in search["sequences"]]
        if ids != list(range(len(ids))):
            problems.append("search: ids are not 0, 1, 2, ...")
        by_id = {s["id"]: s for s in search["sequences"]}
        for s in search["sequences"]:
            parent = by_id.get(s["parent"])
            if s["parent"] >= s["id"] or (s["parent"] >= 0 and parent is None):
                problems.append("search: sequence %d has a bad parent" % s["id"])
            elif parent is not None and parent["actions"] != s["actions"][:-1]:
                problems.append("search: sequence %d does not extend its parent" % s["id"])
            elif s["parent"] < 0 and len(s["actions"]) != 1:
                problems.append("search: sequence %d has no parent but several actions" % s["id"])
        if search["chosen"] >= 0 and by_id.get(search["chosen"], {}).get("end") != "met":
            problems.append("search: the chosen sequence did not meet the goals")
    return problems


def main():
    source, traces = sys.argv[1], sys.argv[2:]
    schema = json.load(open(source + "/docs/trace.schema.json"))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    for path in traces:
        trace = json.load(open(path))
        errors = sorted(validator.iter_errors(trace), key=lambda e: list(e.absolute_path))
        if errors:
            error = errors[0]
            print("%s: not a valid trace at /%s: %s" % (
                path, "/".join(str(p) for p in error.absolute_path), error.message[:300]))
            sys.exit(1)
        problems = consistency(trace)
        if problems:
            print("%s: %s" % (path, problems[0]))
            sys.exit(1)
    print("%d traces valid" % len(traces))


if __name__ == "__main__":
    main()
