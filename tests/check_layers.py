#!/usr/bin/env python3
"""Checks the layout rules of README.md: the top-level modules in their order, each engine room
including only the rooms its row lists, and no source file over 500 lines (STYLE.md). Prints
every breach."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
readme = (root / "README.md").read_text(encoding="utf-8")

order_line = re.search(r"^Each module may use only the ones before it: (.*)$", readme, re.M)
if not order_line:
    sys.exit("README.md: no 'Each module may use only the ones before it' line")
modules = re.findall(r"`([a-z_]+)`", order_line.group(1))

rooms = {}
for row in re.finditer(r"^\| `engine/([a-z_]+)/` \|[^|]*\|([^|]*)\|\s*$", readme, re.M):
    allowed = {name.strip() for name in row.group(2).split(",") if name.strip()}
    rooms[row.group(1)] = allowed
if not rooms:
    sys.exit("README.md: no engine room table")

errors = []
engine = root / "engine"
for folder in sorted(p for p in engine.iterdir() if p.is_dir()):
    if folder.name not in rooms:
        errors.append(f"engine/{folder.name}/: a room missing from README.md's table")
for name, allowed in rooms.items():
    unknown = allowed - rooms.keys()
    if unknown:
        errors.append(f"README.md: room {name} may use unknown rooms {sorted(unknown)}")
for path in sorted(engine.glob("*")):
    if path.is_file():
        errors.append(f"{path.relative_to(root)}: engine files belong in a room")

include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
for module_index, module in enumerate(modules):
    folder = root / module
    if not folder.is_dir():
        continue
    for path in sorted(folder.rglob("*")):
        if path.suffix not in (".hpp", ".cpp"):
            continue
        text = path.read_text(encoding="utf-8")
        relative = path.relative_to(root)
        room = relative.parts[1] if module == "engine" and len(relative.parts) > 2 else None
        for match in include.finditer(text):
            target = match.group(1)
            line = text.count("\n", 0, match.start()) + 1
            parts = target.split("/")
            if parts[0] not in modules:
                continue
            if modules.index(parts[0]) > module_index:
                errors.append(f"{relative}:{line}: {module} may not include {target}")
            if room and parts[0] == "engine" and len(parts) > 2 and parts[1] != room:
                if parts[1] not in rooms.get(room, set()):
                    errors.append(f"{relative}:{line}: engine room {room} may not use {parts[1]} ({target})")

MAX_LINES = 500
for folder in modules + ["bench", "fuzz", "tests", "examples", "include"]:
    for path in sorted((root / folder).rglob("*")):
        if path.suffix in (".hpp", ".cpp") and "build" not in path.parts:
            lines = path.read_text(encoding="utf-8").count("\n")
            if lines > MAX_LINES:
                errors.append(f"{path.relative_to(root)}: {lines} lines, over {MAX_LINES}: split it")

for error in errors:
    print(error)
print(f"layers: {len(modules)} modules, {len(rooms)} engine rooms, {len(errors)} violations")
sys.exit(1 if errors else 0)
