#!/usr/bin/env python3
"""Writes forefinger.bvh and forefinger.mot: a key-framed motion of the sample forefinger
(plain Python 3).

  python3 samples/forefinger/make_motion.py [--jnt forefinger.jnt] [--end forefinger.end]
                                            [-o forefinger.bvh] [--mot forefinger.mot]

The hierarchy is WristJnt (root) -> MCPJnt -> PIPJnt -> DIPJnt -> End Site at the end
effector, with offsets from the joint positions of the .jnt file (cm), so that the BVH's rest
pose is the rig's rest pose and every BVH joint's rest frame is the world's axes.

Each joint turns about its own joint-frame axes (the .jnt matrices): flexion is a positive
rotation about the joint frame's z axis (it moves the tip towards -y), MCP abduction a
rotation about the MCP frame's y axis, abduction first, then flexion. Expressed in the BVH's
axes that local rotation is R_J . R_axis(angle) . R_J^T (R_J: the joint frame's axes as
columns), written as the channels Zrotation Yrotation Xrotation (R = Rz . Ry . Rx, degrees).

308 frames (the thesis's training clip length) at 30 frames per second: four flex-extend
cycles of 77 frames, each from the rest pose and back, of differing depth; the PIP lags the
MCP within each cycle; DIP = 2/3 PIP exactly at every frame (eq. 4.7); MCP abduction swings
+-12 degrees over two slower cycles. All angles stay within eq. 4.1-4.4: MCP 0-90, PIP 0-110,
DIP 0-90, abduction +-15 degrees.

forefinger.mot holds the same motion as joint angles, an OpenSim motion table (degrees) with
one column per rig coordinate (MCPJnt_abduction, MCPJnt_flexion, PIPJnt_flexion,
DIPJnt_flexion), for `mocap-to-vectors forefinger.mot --rig forefinger.rig`.
"""

import argparse
import math
import os

FRAMES = 308
FRAME_TIME = 1.0 / 30
CYCLE = 77                          # frames per flex-extend cycle: 4 cycles
DEPTHS = [1.0, 0.55, 0.85, 0.7]     # each cycle's depth, a fraction of the peak angles
MCP_PEAK, PIP_PEAK = 80.0, 100.0    # degrees, at depth 1
DIP_PER_PIP = 2.0 / 3.0             # eq. 4.7
ABDUCTION_PEAK = 12.0               # degrees
ABDUCTION_PERIOD = 154              # frames
PIP_LAG = 1.15                      # the PIP follows phase**PIP_LAG of the MCP's phase
LIMITS = {"MCP": (0, 90), "PIP": (0, 110), "DIP": (0, 90), "ABD": (-15, 15)}
CHAIN = ["WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"]


def read_tagged_matrices(path, block):
    """{name: 4x4 matrix as rows} of every <block> of a thesis tagged file."""
    matrices, name, rows, in_matrix = {}, None, [], False
    for raw in open(path):
        line = raw.strip()
        low = line.lower()
        if low == "<" + block + ">":
            name, rows = None, []
        elif low.startswith("name="):
            name = line.split("=", 1)[1].strip()
        elif low == "<matrix>":
            in_matrix, rows = True, []
        elif low == "</matrix>":
            in_matrix = False
            matrices[name] = rows
        elif in_matrix and line:
            rows.append([float(x) for x in line.split()])
    return matrices


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def apply(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def rot(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "x":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def normalize(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def joint_rotation(maya_rows):
    """R_J: the joint frame's axes (Maya rows) as columns, orthonormalised (Gram-Schmidt)."""
    x = normalize(maya_rows[0][:3])
    y = maya_rows[1][:3]
    d = sum(a * b for a, b in zip(x, y))
    y = normalize([b - d * a for a, b in zip(x, y)])
    z = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]
    return [[x[i], y[i], z[i]] for i in range(3)]


def zyx_degrees(r):
    """(z, y, x) with r = Rz(z) . Ry(y) . Rx(x); |y| stays far from 90 degrees here."""
    y = math.asin(max(-1.0, min(1.0, -r[2][0])))
    x = math.atan2(r[2][1], r[2][2])
    z = math.atan2(r[1][0], r[0][0])
    return [math.degrees(z), math.degrees(y), math.degrees(x)]


def angles_at(frame):
    """Joint-axis angles (degrees) at 0-based frame: MCP flexion, abduction, PIP, DIP."""
    cycle, phase = divmod(frame, CYCLE)
    phase /= CYCLE
    depth = DEPTHS[cycle]
    mcp = depth * MCP_PEAK * (1 - math.cos(2 * math.pi * phase)) / 2
    pip = depth * PIP_PEAK * (1 - math.cos(2 * math.pi * phase ** PIP_LAG)) / 2
    abduction = ABDUCTION_PEAK * math.sin(2 * math.pi * frame / ABDUCTION_PERIOD)
    return {"MCP": mcp, "ABD": abduction, "PIP": pip, "DIP": DIP_PER_PIP * pip}


def local_rotations(R, angles):
    """Each joint's rotation in the BVH's axes: R_J . R_axis . R_J^T."""
    axis = {
        "WristJnt": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
        "MCPJnt": mat_mul(rot("y", angles["ABD"]), rot("z", angles["MCP"])),
        "PIPJnt": rot("z", angles["PIP"]),
        "DIPJnt": rot("z", angles["DIP"]),
    }
    return {j: mat_mul(mat_mul(R[j], axis[j]), transpose(R[j])) for j in CHAIN}


def tip_position(positions, end, local):
    """Forward kinematics of the BVH chain: the end effector in world (cm)."""
    points = [positions[j] for j in CHAIN] + [end]
    world = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    p = positions["WristJnt"]
    for i, joint in enumerate(CHAIN):
        world = mat_mul(world, local[joint])
        offset = [b - a for a, b in zip(points[i], points[i + 1])]
        p = [a + b for a, b in zip(p, apply(world, offset))]
    return p


def check(positions, end, R):
    for frame in range(FRAMES):
        for key, value in angles_at(frame).items():
            low, high = LIMITS[key]
            assert low - 1e-9 <= value <= high + 1e-9, (frame, key, value)
        for joint, r in local_rotations(R, angles_at(frame)).items():
            z, y, x = zyx_degrees(r)
            back = mat_mul(mat_mul(rot("z", z), rot("y", y)), rot("x", x))
            assert all(abs(back[i][k] - r[i][k]) < 1e-12 for i in range(3) for k in range(3)), (frame, joint)
    rest = tip_position(positions, end, local_rotations(R, {"MCP": 0, "ABD": 0, "PIP": 0, "DIP": 0}))
    assert all(abs(a - b) < 1e-9 for a, b in zip(rest, end)), "the rest pose is not the rig's"
    flexed = tip_position(positions, end, local_rotations(R, {"MCP": 30, "ABD": 0, "PIP": 0, "DIP": 0}))
    assert flexed[1] < end[1], "flexion does not move the tip towards -y"


def bvh_text(positions, end, R):
    def line(depth, text):
        return "\t" * depth + text + "\n"

    def triple(v):
        return " ".join("%.6f" % x for x in v)

    text = "HIERARCHY\n"
    points = [positions[j] for j in CHAIN] + [end]
    for depth, joint in enumerate(CHAIN):
        text += line(depth, ("ROOT " if depth == 0 else "JOINT ") + joint)
        text += line(depth, "{")
        if depth == 0:
            text += line(depth + 1, "OFFSET 0.000000 0.000000 0.000000")
            text += line(depth + 1, "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation")
        else:
            text += line(depth + 1, "OFFSET " + triple([b - a for a, b in zip(points[depth - 1], points[depth])]))
            text += line(depth + 1, "CHANNELS 3 Zrotation Yrotation Xrotation")
    depth = len(CHAIN)
    text += line(depth, "End Site")
    text += line(depth, "{")
    text += line(depth + 1, "OFFSET " + triple([b - a for a, b in zip(points[-2], points[-1])]))
    text += line(depth, "}")
    for depth in reversed(range(len(CHAIN))):
        text += line(depth, "}")
    text += "MOTION\nFrames: %d\nFrame Time: %.10f\n" % (FRAMES, FRAME_TIME)
    for frame in range(FRAMES):
        local = local_rotations(R, angles_at(frame))
        values = list(positions["WristJnt"])
        for joint in CHAIN:
            values += zyx_degrees(local[joint])
        text += " ".join("%.6f" % (0.0 if abs(v) < 5e-7 else v) for v in values) + "\n"
    return text


def mot_text():
    columns = ["MCPJnt_abduction", "MCPJnt_flexion", "PIPJnt_flexion", "DIPJnt_flexion"]
    text = "forefinger\nversion=1\nnRows=%d\nnColumns=%d\ninDegrees=yes\nendheader\n" % (FRAMES, len(columns) + 1)
    text += "\t".join(["time"] + columns) + "\n"
    for frame in range(FRAMES):
        a = angles_at(frame)
        values = [frame * FRAME_TIME, a["ABD"], a["MCP"], a["PIP"], a["DIP"]]
        text += "%.9f\t" % values[0] + "\t".join("%.6f" % v for v in values[1:]) + "\n"
    return text


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--jnt", default=os.path.join(here, "forefinger.jnt"))
    parser.add_argument("--end", default=os.path.join(here, "forefinger.end"))
    parser.add_argument("-o", "--output", default=os.path.join(here, "forefinger.bvh"))
    parser.add_argument("--mot", default=os.path.join(here, "forefinger.mot"))
    args = parser.parse_args()
    joints = read_tagged_matrices(args.jnt, "jnt")
    end = read_tagged_matrices(args.end, "endeffectorpoint")
    positions = {j: joints[j][3][:3] for j in CHAIN}
    R = {j: joint_rotation(joints[j]) for j in CHAIN}
    end_point = list(end.values())[0][3][:3]
    check(positions, end_point, R)
    with open(args.output, "w", newline="\n") as out:
        out.write(bvh_text(positions, end_point, R))
    with open(args.mot, "w", newline="\n") as out:
        out.write(mot_text())


if __name__ == "__main__":
    main()
