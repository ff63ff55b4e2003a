#!/usr/bin/env python3
"""Makes forefinger.mus, the forefinger's eight muscles of the thesis's table 6.3, from
appendix C's three extensors (appendix-c-extensors.mus) and box bones (forefinger.bdy).

  make_muscles.py [SAMPLE_DIR]     writes SAMPLE_DIR/forefinger.mus (default: this folder)

- The three extensors are copied verbatim.
- Each flexor mirrors the extensor of the same name to the palmar side of each bone: every
  locator is reflected through its bone's mid-plane, the plane through the bone's centre
  (the mean of its .bdy vertices) normal to the locator's y axis (which points out of the
  dorsal face). The reflected frame keeps its x axis and turns y and z over (a rotation of
  180 degrees about x), so that y points out of the palmar face.
- The abductor and the adductor follow the proximal extensor's three locators (origin and
  an intermediate on the metacarpal, insertion on the proximal phalanx) but on the bone's
  lateral faces: from the point of the bone's long axis level with the extensor's locator,
  a ray along +z (abductor, the radial side of a right hand, towards the thumb) or -z
  (adductor, the ulnar side) finds the face, as a click of the thesis's Maya locator tool
  would; the locator's y axis is that face's outward normal.

Plain Python 3, no numpy. All lengths in the files' unit (cm).
"""

import itertools
import math
import os
import sys

EXTENSORS = ["distalEXT", "interEXT", "proxiEXT"]
FLEXORS = {"distalEXT": "distalFLEX", "interEXT": "interFLEX", "proxiEXT": "proxiFLEX"}
LATERAL = [("ABD", +1.0), ("ADD", -1.0)]  # muscle, side along z


# ---- vectors (3-tuples)

def add(a, b): return tuple(x + y for x, y in zip(a, b))
def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def scale(a, s): return tuple(x * s for x in a)
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def unit(a): return scale(a, 1.0 / math.sqrt(dot(a, a)))


# ---- reading the samples

def read_bdy(path):
    """{bone name: [vertex]}"""
    bones, name = {}, None
    for line in open(path):
        line = line.strip()
        if line.startswith("NAME="):
            name = line[5:]
            bones[name] = []
        elif line and line[0] not in "<N":
            bones[name].append(tuple(float(v) for v in line.split()))
    return bones


def read_locators(path):
    """[(group id, [(tag, order, segment, [row0, row1, row2, row3])])]: one strand per group."""
    groups, rows = [], None
    for line in open(path):
        line = line.strip()
        if line.startswith("<musclegroup id="):
            groups.append((line[len("<musclegroup id="):-1], []))
        elif line in ("<origin>", "<intermediate>", "<insertion>"):
            locator = {"tag": line[1:-1]}
        elif line.startswith("order="):
            locator["order"] = int(line[6:])
        elif line.startswith("segment="):
            locator["segment"] = line[8:]
        elif line == "<matrix>":
            rows = []
        elif line == "</matrix>":
            locator["rows"] = rows
            groups[-1][1].append(locator)
            rows = None
        elif rows is not None and line:
            rows.append(tuple(float(v) for v in line.split()))
    return groups


def verbatim_groups(path):
    """The lines of the file between <muscleset> and its closing tag, as written."""
    lines = open(path).read().split("\n")
    first = next(i for i, line in enumerate(lines) if line.strip() == "<muscleset>")
    last = max(i for i, line in enumerate(lines) if line.strip() in ("</muscleset>", "</muscleaset>"))
    return lines[first + 1:last]


# ---- geometry

def hull_planes(points):
    """The face planes (outward unit normal n, offset d: inside n.x <= d) of the convex hull
    of a few points, by brute force over triples."""
    planes = []
    size = max(math.dist(a, b) for a, b in itertools.combinations(points, 2))
    for a, b, c in itertools.combinations(points, 3):
        n = cross(sub(b, a), sub(c, a))
        if math.sqrt(dot(n, n)) < 1e-9 * size * size:
            continue
        n = unit(n)
        d = dot(n, a)
        sides = [dot(n, p) - d for p in points]
        if all(s <= 1e-9 * size for s in sides):
            plane = (n, d)
        elif all(s >= -1e-9 * size for s in sides):
            plane = (scale(n, -1.0), -d)
        else:
            continue
        if not any(dot(plane[0], m) > 1 - 1e-6 and abs(plane[1] - e) < 1e-6 * size for m, e in planes):
            planes.append(plane)
    return planes


def ray_exit(planes, origin, direction):
    """Where the ray from `origin` (inside the hull) along `direction` leaves it, and the
    outward normal of the face it leaves through."""
    best = None
    for n, d in planes:
        along = dot(n, direction)
        if along > 1e-12:
            t = (d - dot(n, origin)) / along
            if best is None or t < best[0]:
                best = (t, n)
    t, n = best
    return add(origin, scale(direction, t)), n


def centre(points):
    return scale(tuple(map(sum, zip(*points))), 1.0 / len(points))


# ---- new locators

def mirrored(locator, bones):
    """The locator reflected through its bone's mid-plane normal to its y axis."""
    x, y, z, foot = (row[:3] for row in locator["rows"])
    c = centre(bones[locator["segment"]])
    n = unit(y)
    foot = sub(foot, scale(n, 2 * dot(sub(foot, c), n)))
    return dict(locator, rows=[x, scale(y, -1.0), scale(z, -1.0), foot])


def lateral(locator, bones, side):
    """The locator moved to the bone's lateral face on `side` (+1: +z, -1: -z)."""
    x, y, z, foot = (row[:3] for row in locator["rows"])
    points = bones[locator["segment"]]
    c = centre(points)
    x = unit(x)
    on_axis = add(c, scale(x, dot(sub(foot, c), x)))
    foot, normal = ray_exit(hull_planes(points), on_axis, scale(unit(z), side))
    x = unit(sub(x, scale(normal, dot(x, normal))))
    return dict(locator, rows=[x, normal, cross(x, normal), foot])


# ---- writing

def number(value):
    text = "%.10g" % value
    return "0" if text in ("-0", "0") else text


def group_lines(group_id, locators):
    lines = ["<musclegroup id=%s>" % group_id, "<muscle>"]
    for locator in locators:
        lines += ["<%s>" % locator["tag"], "order=%d" % locator["order"], "segment=" + locator["segment"],
                  "<matrix>"]
        for k, row in enumerate(locator["rows"]):
            lines.append(" ".join(number(v) for v in row) + (" 1" if k == 3 else " 0"))
        lines += ["</matrix>", "</%s>" % locator["tag"]]
    return lines + ["</muscle>", "</musclegroup>"]


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    extensors_path = os.path.join(folder, "appendix-c-extensors.mus")
    bones = read_bdy(os.path.join(folder, "forefinger.bdy"))
    extensors = dict(read_locators(extensors_path))
    lines = ["<muscleset>"] + verbatim_groups(extensors_path)
    for name in EXTENSORS:
        lines += group_lines("muscleGrp_" + FLEXORS[name], [mirrored(l, bones) for l in extensors["muscleGrp_" + name]])
    for name, side in LATERAL:
        lines += group_lines("muscleGrp_" + name, [lateral(l, bones, side) for l in extensors["muscleGrp_proxiEXT"]])
    lines.append("</muscleset>")
    with open(os.path.join(folder, "forefinger.mus"), "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
