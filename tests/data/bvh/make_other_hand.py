#!/usr/bin/env python3
"""Writes other_hand.bvh: a Mixamo-style capture of an index finger that is not the sample
forefinger's skeleton (mixamorig names, bones 1.15 times as long and turned 10 degrees about y
from the sample's, the hand standing 60 cm away), for tests that fit a capture of another
skeleton onto the sample rig. Run it here to rewrite the file: python3 make_other_hand.py
"""

import math

# The sample forefinger's bones (samples/forefinger/forefinger.bvh, cm): metacarpal, proximal,
# middle and distal phalanx.
BONES = [(-9.223080, -1.476605, 0.929962), (-5.215641, -1.533189, -0.040671),
         (-2.295240, -0.908517, -0.121705), (-1.480819, -1.635619, -0.532632)]
SCALE = 1.15
TURN = math.radians(10)
NAMES = ["mixamorig:RightHand", "mixamorig:RightHandIndex1", "mixamorig:RightHandIndex2", "mixamorig:RightHandIndex3"]
FRAMES = 12


def turned(v):
    x, y, z = (SCALE * c for c in v)
    return (math.cos(TURN) * x + math.sin(TURN) * z, y, -math.sin(TURN) * x + math.cos(TURN) * z)


def number(value):
    return f"{value:.6f}"


def main():
    lines = ["HIERARCHY", f"ROOT {NAMES[0]}", "{", "\tOFFSET 0.000000 0.000000 0.000000",
             "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"]
    indent = "\t"
    for k in range(1, 4):
        lines += [f"{indent}JOINT {NAMES[k]}", f"{indent}{{",
                  f"{indent}\tOFFSET " + " ".join(number(c) for c in turned(BONES[k - 1])),
                  f"{indent}\tCHANNELS 3 Zrotation Yrotation Xrotation"]
        indent += "\t"
    lines += [f"{indent}End Site", f"{indent}{{", f"{indent}\tOFFSET " + " ".join(number(c) for c in turned(BONES[3])),
              f"{indent}}}"]
    for k in range(3, -1, -1):
        indent = "\t" * k
        lines.append(f"{indent}}}")
    lines += ["MOTION", f"Frames: {FRAMES}", "Frame Time: 0.0333333333"]
    for f in range(FRAMES):
        bend = 60.0 * f / (FRAMES - 1)  # degrees, about each joint's z: the finger curls
        values = [65.326833, 12.083838, 20.830848, 0, 0, 0]
        values += [bend * 0.5, 0, 0, bend, 0, 0, bend * 0.7, 0, 0]
        lines.append(" ".join(number(v) for v in values))
    with open("other_hand.bvh", "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
