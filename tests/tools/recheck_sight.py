#!/usr/bin/env python3
"""Re-checks a trace's sight lines from the trace alone, without the engine: each line cast in
the frame's world is tested against the frame's shapes (ray against box, cylinder, sphere,
capsule), its field of view against the agent's eye, and its verdict against what the trace
says the agent saw. Usage: recheck_sight.py TRACE [MIN_LINES]; prints how many lines agreed and
exits 1 on the first disagreement, or when fewer than MIN_LINES lines could be re-checked."""
import json
import math
import sys

EPS = 1e-7


def rotate_inverse(q, v):
    """v in the frame of the unit quaternion q = [w, x, y, z] (world to local)."""
    w, x, y, z = q
    x, y, z = -x, -y, -z
    # v' = q v q*, with q the conjugate: the standard formula.
    tx = 2 * (y * v[2] - z * v[1])
    ty = 2 * (z * v[0] - x * v[2])
    tz = 2 * (x * v[1] - y * v[0])
    return [v[0] + w * tx + (y * tz - z * ty),
            v[1] + w * ty + (z * tx - x * tz),
            v[2] + w * tz + (x * ty - y * tx)]


def slab(o, d, half, lo, hi):
    if d == 0:
        return (lo, hi) if abs(o) < half else None
    t0, t1 = (-half - o) / d, (half - o) / d
    if t0 > t1:
        t0, t1 = t1, t0
    lo, hi = max(lo, t0), min(hi, t1)
    return (lo, hi) if lo < hi else None


def disc(o, d, r, lo, hi):
    a = d[0] ** 2 + d[1] ** 2
    b = o[0] * d[0] + o[1] * d[1]
    c = o[0] ** 2 + o[1] ** 2 - r * r
    if a == 0:
        return (lo, hi) if c < 0 else None
    k = b * b - a * c
    if k <= 0:
        return None
    root = math.sqrt(k)
    lo, hi = max(lo, (-b - root) / a), min(hi, (-b + root) / a)
    return (lo, hi) if lo < hi else None


def ball(o, d, c, r):
    off = [o[i] - c[i] for i in range(3)]
    a = sum(x * x for x in d)
    b = sum(off[i] * d[i] for i in range(3))
    cc = sum(x * x for x in off) - r * r
    if a == 0:
        return 0.0 if cc < 0 else None
    k = b * b - a * cc
    if k <= 0:
        return None
    root = math.sqrt(k)
    lo, hi = max(0.0, (-b - root) / a), min(1.0, (-b + root) / a)
    return lo if lo < hi else None


def entry(shape, start, end):
    """Where the segment first enters the shape's interior (fraction of the way), or None."""
    d = [end[i] - start[i] for i in range(3)]
    p = shape["position"]
    if shape["primitive"] == "sphere":
        return ball(start, d, p, shape["radius"])
    o = rotate_inverse(shape["rotation"], [start[i] - p[i] for i in range(3)])
    dl = rotate_inverse(shape["rotation"], d)
    if shape["primitive"] == "box":
        span = (0.0, 1.0)
        for axis in range(3):
            span = slab(o[axis], dl[axis], shape["size"][axis] / 2, *span)
            if span is None:
                return None
        return span[0]
    half, r = shape["length"] / 2, shape["radius"]
    span = slab(o[2], dl[2], half, 0.0, 1.0)
    span = disc(o, dl, r, *span) if span else None
    first = span[0] if span else None
    if shape["primitive"] == "cylinder":
        return first
    for cz in (half, -half):
        t = ball(o, dl, [0, 0, cz], r)
        if t is not None and (first is None or t < first):
            first = t
    return first


def in_view(eye, point):
    f, u = eye["forward"], eye["up"]
    left = [u[1] * f[2] - u[2] * f[1], u[2] * f[0] - u[0] * f[2], u[0] * f[1] - u[1] * f[0]]
    v = [point[i] - eye["position"][i] for i in range(3)]
    x = sum(v[i] * f[i] for i in range(3))
    y = sum(v[i] * left[i] for i in range(3))
    z = sum(v[i] * u[i] for i in range(3))
    if x * x + y * y + z * z > eye["range"] ** 2:
        return False
    h, vv = math.radians(eye["fov_deg"]) / 2, math.radians(eye["vfov_deg"]) / 2
    if h < math.pi / 2:
        if not (x > 0 and abs(y) <= math.tan(h) * x):
            return False
    elif h < math.pi and abs(math.atan2(y, x)) > h:
        return False
    if vv < math.pi / 2:
        return z * z <= math.tan(vv) ** 2 * (x * x + y * y)
    return True


def same_owner(a, b):
    return a["kind"] == b["kind"] and a["name"] == b["name"] and a.get("part") == b.get("part")


def main():
    trace = json.load(open(sys.argv[1]))
    minimum = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    checked = 0
    for frame in trace["frames"]:
        if "shapes" not in frame:
            continue
        shapes = trace["static_shapes"] + frame["shapes"]
        eyes = {eye["agent"]: eye for eye in frame["eyes"]}
        sees = {tuple(s["path"]): s for s in frame["sees"]}
        where = "frame %d" % frame["frame"]
        for line in frame["sight_lines"]:
            if line["world"] != [] or not line["path"]:
                continue  # cast in a model's beliefs, which the trace does not draw
            observer = line["path"][-1]
            eye = eyes[observer]
            target = line["target"]
            if max(abs(line["from"][i] - eye["position"][i]) for i in range(3)) > EPS:
                sys.exit("%s: a line does not start at %s's eye" % (where, observer))
            best, blocker = None, None
            for shape in shapes:
                owner = shape["owner"]
                if owner["kind"] == target["kind"] and owner["name"] == target["name"]:
                    continue  # the target never blocks its own sight
                if owner["kind"] == "agent" and owner["name"] == observer and \
                        owner.get("part") == eye["head"]:
                    continue  # nor the observer's own head
                t = entry(shape, line["from"], line["to"])
                if t is not None and (best is None or t < best):
                    best, blocker = t, owner
            clear = best is None
            if clear != (line["blocker"] is None):
                sys.exit("%s: %s's line to %s: the trace says %s, the shapes say %s" % (
                    where, observer, target["name"], "clear" if line["blocker"] is None else
                    "blocked", "clear" if clear else "blocked by " + blocker["name"]))
            if not clear:
                point = [line["from"][i] + best * (line["to"][i] - line["from"][i])
                         for i in range(3)]
                if not same_owner(blocker, line["blocker"]) or \
                        max(abs(point[i] - line["blocked_at"][i]) for i in range(3)) > 1e-6:
                    sys.exit("%s: %s's line to %s is first blocked by %s at %s, not %s at %s" % (
                        where, observer, target["name"], blocker, point, line["blocker"],
                        line["blocked_at"]))
            view = in_view(eye, line["to"])
            if view != line["in_view"]:
                sys.exit("%s: %s's line to %s: in view %s, the trace says %s" % (
                    where, observer, target["name"], view, line["in_view"]))
            if (view and clear) != line["visible"]:
                sys.exit("%s: %s's line to %s: visible is wrong" % (where, observer,
                                                                  target["name"]))
            seen_list = sees[tuple(line["path"])]
            key = "objects" if target["kind"] == "object" else "agents"
            field = "object" if target["kind"] == "object" else "agent"
            seen = any(s[field] == target["name"] for s in seen_list[key])
            if seen != line["seen"] or seen != line["visible"]:
                sys.exit("%s: %s's line to %s says %s, the percepts say %s" % (
                    where, observer, target["name"], "seen" if line["visible"] else "unseen",
                    "seen" if seen else "unseen"))
            checked += 1
    if checked < minimum:
        sys.exit("only %d sight lines re-checked (wanted %d)" % (checked, minimum))
    print("%d sight lines agree" % checked)


if __name__ == "__main__":
    main()
