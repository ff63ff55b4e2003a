#!/usr/bin/env python3
"""Compares two sinew outputs number by number, for the integration tests.

  compare_numbers.py vec A.vec B.vec TOLERANCE     the same text and chains, every number (m,
                                                   rad) within TOLERANCE, from the first frame
  compare_numbers.py mot A.mot B.mot TOLERANCE     every column of B that A has, row by row,
                                                   within TOLERANCE in radians (or metres)

Prints the largest difference; exits 1 where it passes TOLERANCE or the texts differ.
"""

import math
import re
import sys

NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def compare_vec(a_path, b_path):
    a, b = (open(p).read() for p in (a_path, b_path))
    a, b = a[a.index("<frame="):], b[b.index("<frame="):]
    if NUMBER.split(a) != NUMBER.split(b):
        sys.exit(f"{a_path} and {b_path}: the texts around the numbers differ")
    pairs = zip(map(float, NUMBER.findall(a)), map(float, NUMBER.findall(b)))
    return max(abs(x - y) for x, y in pairs)


def read_table(path):
    lines = open(path).read().splitlines()
    header = lines[:lines.index("endheader")]
    degrees = any(line.strip().lower() == "indegrees=yes" for line in header)
    columns = lines[len(header) + 1].split("\t")
    rows = [[float(v) for v in line.split("\t")] for line in lines[len(header) + 2:] if line.strip()]
    scale = math.pi / 180 if degrees else 1.0
    return {name: [row[c] * (scale if name != "time" else 1.0) for row in rows] for c, name in enumerate(columns)}


def compare_mot(a_path, b_path):
    a, b = read_table(a_path), read_table(b_path)
    shared = [name for name in b if name in a and name != "time"]
    if not shared:
        sys.exit(f"{a_path} and {b_path}: no column in common")
    if len(a[shared[0]]) != len(b[shared[0]]):
        sys.exit(f"{a_path} and {b_path}: {len(a[shared[0]])} and {len(b[shared[0]])} rows")
    return max(abs(x - y) for name in shared for x, y in zip(a[name], b[name]))


def main():
    if len(sys.argv) != 5 or sys.argv[1] not in ("vec", "mot"):
        sys.exit(__doc__)
    kind, a_path, b_path, tolerance = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    largest = compare_vec(a_path, b_path) if kind == "vec" else compare_mot(a_path, b_path)
    print(f"{a_path} against {b_path}: largest difference {largest:.3g} (tolerance {tolerance:g})")
    sys.exit(0 if largest <= tolerance else 1)


if __name__ == "__main__":
    main()
