#!/usr/bin/env python3
"""A small skinned hand as a GLB, in the layout of the WebXR hand models (left.glb/right.glb of
the WebXR input profiles): 25 joints named as the WebXR Hand Input specification names them
(wrist, thumb-metacarpal ... pinky-finger-tip), one skinned mesh whose vertices follow them.

  make_skinned_hand.py OUT.glb [--animate]

Each bone (a joint to its child) is a box 16 mm wide: its vertices weigh their bone's joint
most (the four at the bone's start 0.7, the parent joint 0.3), so a reader that takes each
vertex's largest weight finds one box per joint; the tip joints (leaves) weigh no vertex,
as in the WebXR models. The inverse bind matrices are the rest pose's. --animate adds a
one-second curl of every finger (the proximal, intermediate and distal joints about x).
Standard library only: the test suite runs it at test time.
"""

import json
import math
import struct
import sys

FINGERS = {  # name: (knuckle x, metacarpal length, phalanx lengths), metres
    "thumb": (-0.035, 0.035, [0.032, 0.028]),
    "index-finger": (-0.018, 0.070, [0.040, 0.025, 0.020]),
    "middle-finger": (0.000, 0.068, [0.044, 0.028, 0.021]),
    "ring-finger": (0.018, 0.064, [0.040, 0.026, 0.020]),
    "pinky-finger": (0.034, 0.058, [0.032, 0.020, 0.018]),
}
PHALANGES = {2: ["phalanx-proximal", "phalanx-distal"],
             3: ["phalanx-proximal", "phalanx-intermediate", "phalanx-distal"]}
HALF_WIDTH = 0.008


def skeleton():
    """Joints as (name, parent index, translation in the parent), parents first."""
    joints = [("wrist", -1, (0.0, 0.0, 0.0))]
    for finger, (x, metacarpal, phalanges) in FINGERS.items():
        names = ["metacarpal"] + PHALANGES[len(phalanges)] + ["tip"]
        lengths = [metacarpal] + phalanges
        parent, offset = 0, (x, 0.0, 0.0)
        for k, name in enumerate(names):
            joints.append((finger + "-" + name, parent, offset))
            parent = len(joints) - 1
            if k < len(lengths):
                offset = (0.0, lengths[k], 0.0)
    return joints


def world_positions(joints):
    positions = []
    for _, parent, (x, y, z) in joints:
        px, py, pz = positions[parent] if parent >= 0 else (0.0, 0.0, 0.0)
        positions.append((px + x, py + y, pz + z))
    return positions


def bone_boxes(joints, positions):
    """Vertices (position, joints, weights) and triangles of one box per joint with a child."""
    vertices, triangles = [], []
    children = {}
    for j, (_, parent, _) in enumerate(joints):
        children.setdefault(parent, []).append(j)
    for j in range(len(joints)):
        for child in children.get(j, [])[:1] if j else []:
            (x0, y0, z0), (x1, y1, z1) = positions[j], positions[child]
            base = len(vertices)
            for end, (x, y, z) in enumerate(((x0, y0, z0), (x1, y1, z1))):
                for dx, dz in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                    parent = joints[j][1]
                    weights = (0.7, 0.3) if end == 0 and parent >= 0 else (1.0, 0.0)
                    vertices.append(((x + dx * HALF_WIDTH, y, z + dz * HALF_WIDTH),
                                     (j, max(parent, 0)), weights))
            quads = [(0, 1, 2, 3), (7, 6, 5, 4), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3),
                     (3, 7, 4, 0)]
            for a, b, c, d in quads:
                triangles += [(base + a, base + b, base + c), (base + a, base + c, base + d)]
    # The wrist's own block: the palm between the knuckles, weighted to the wrist alone.
    base = len(vertices)
    for x in (-0.04, 0.045):
        for y in (0.0, 0.02):
            for z in (-HALF_WIDTH, HALF_WIDTH):
                vertices.append(((x, y, z), (0, 0), (1.0, 0.0)))
    for a, b, c, d in [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4),
                       (1, 5, 7, 3)]:
        triangles += [(base + a, base + b, base + c), (base + a, base + c, base + d)]
    return vertices, triangles


class Buffer:
    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, fmt, rows, component, kind, **extra):
        while len(self.data) % 4:
            self.data.append(0)
        start = len(self.data)
        for row in rows:
            self.data += struct.pack("<" + fmt, *row)
        self.views.append({"buffer": 0, "byteOffset": start, "byteLength": len(self.data) - start})
        accessor = {"bufferView": len(self.views) - 1, "componentType": component,
                    "count": len(rows), "type": kind}
        accessor.update(extra)
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def curl_animation(buffer, joints):
    times = [0.0, 0.5, 1.0]
    t = buffer.add("f", [(v,) for v in times], 5126, "SCALAR", min=[0.0], max=[1.0])
    channels, samplers = [], []
    for j, (name, _, _) in enumerate(joints):
        if "phalanx" not in name:
            continue
        keys = []
        for k in range(len(times)):
            angle = math.radians(35.0 * k)  # about x: the finger bends towards -z
            keys.append((-math.sin(angle / 2), 0.0, 0.0, math.cos(angle / 2)))
        output = buffer.add("ffff", keys, 5126, "VEC4")
        samplers.append({"input": t, "output": output, "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1,
                         "target": {"node": j + 1, "path": "rotation"}})
    return {"name": "curl", "channels": channels, "samplers": samplers}


def main(argv):
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--animate"):
        sys.exit("usage: make_skinned_hand.py OUT.glb [--animate]")
    joints = skeleton()
    positions = world_positions(joints)
    vertices, triangles = bone_boxes(joints, positions)
    buffer = Buffer()
    points = [v[0] for v in vertices]
    position = buffer.add("fff", points, 5126, "VEC3",
                          min=[min(p[i] for p in points) for i in range(3)],
                          max=[max(p[i] for p in points) for i in range(3)])
    joint_indices = buffer.add("BBBB", [v[1] + (0, 0) for v in vertices], 5121, "VEC4")
    weights = buffer.add("ffff", [v[2] + (0.0, 0.0) for v in vertices], 5126, "VEC4")
    indices = buffer.add("HHH", triangles, 5123, "SCALAR")
    buffer.accessors[indices]["count"] *= 3
    inverse_bind = buffer.add(
        "16f", [(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -x, -y, -z, 1) for x, y, z in positions],
        5126, "MAT4")
    nodes = [{"name": "hand", "mesh": 0, "skin": 0}]
    for j, (name, parent, offset) in enumerate(joints):
        node = {"name": name, "translation": list(offset)}
        kids = [k + 1 for k, joint in enumerate(joints) if joint[1] == j]
        if kids:
            node["children"] = kids
        nodes.append(node)
    gltf = {
        "asset": {"version": "2.0", "generator": "sinew tests/data/gltf/make_skinned_hand.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": position, "JOINTS_0": joint_indices,
                                                   "WEIGHTS_0": weights},
                                    "indices": indices}]}],
        "skins": [{"inverseBindMatrices": inverse_bind, "joints": list(range(1, len(nodes))),
                   "skeleton": 1}],
    }
    if len(argv) == 3:
        gltf["animations"] = [curl_animation(buffer, joints)]
    gltf["accessors"], gltf["bufferViews"] = buffer.accessors, buffer.views
    while len(buffer.data) % 4:
        buffer.data.append(0)
    gltf["buffers"] = [{"byteLength": len(buffer.data)}]
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    body += struct.pack("<II", len(buffer.data), 0x004E4942) + bytes(buffer.data)
    with open(argv[1], "wb") as out:
        out.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


if __name__ == "__main__":
    main(sys.argv)
