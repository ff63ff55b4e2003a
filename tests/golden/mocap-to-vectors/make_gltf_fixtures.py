#!/usr/bin/env python3
"""Writes the glTF fixtures of the mocap-to-vectors golden tests (plain Python 3).

  python3 tests/golden/mocap-to-vectors/make_gltf_fixtures.py

A four-node chain Root -> Mid -> Tip -> End (0.1, 0.05 and 0.02 m along x) with two
animations, each one second long:
  0 "bend": Mid turns 0 -> 90 degrees about z (LINEAR, slerp); Root steps up 0.1 m in y at
           0.5 s (STEP); Tip scales 1 -> 2 (LINEAR), so End's offset doubles.
  1 "curl": Tip turns 0 -> 90 degrees about z (CUBICSPLINE, zero tangents: the normalised
           Hermite blend of the two keys, 45 degrees at 0.5 s).
Written as gltf-animation/finger.gltf (buffer embedded as base64) and gltf-binary/finger.glb,
and broken variants for the error cases.
"""

import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def floats(values):
    return struct.pack("<%df" % len(values), *values)


def model(buffer_length_cut=0):
    s = math.sin(math.pi / 4)
    c = math.cos(math.pi / 4)
    blobs = [
        ("times", floats([0, 1]), "SCALAR", 2),
        ("quarter", floats([0, 0, 0, 1, 0, 0, s, c]), "VEC4", 2),
        ("step_times", floats([0, 0.5]), "SCALAR", 2),
        ("step", floats([0, 0, 0, 0, 0.1, 0]), "VEC3", 2),
        ("grow", floats([1, 1, 1, 2, 2, 2]), "VEC3", 2),
        # CUBICSPLINE: in-tangent, value, out-tangent per key.
        ("cubic", floats([0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0] + [0, 0, 0, 0, 0, 0, s, c, 0, 0, 0, 0]), "VEC4", 6),
    ]
    data, views, accessors = b"", [], []
    for name, blob, kind, count in blobs:
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob)})
        accessor = {"bufferView": len(views) - 1, "componentType": 5126, "count": count, "type": kind}
        if kind == "SCALAR":
            accessor["min"] = [min(struct.unpack("<%df" % count, blob))]
            accessor["max"] = [max(struct.unpack("<%df" % count, blob))]
        accessors.append(accessor)
        data += blob
    index = {name: i for i, (name, _, _, _) in enumerate(blobs)}
    gltf = {
        "asset": {"version": "2.0", "generator": "sinew make_gltf_fixtures.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [
            {"name": "Root", "children": [1]},
            {"name": "Mid", "translation": [0.1, 0, 0], "children": [2]},
            {"name": "Tip", "translation": [0.05, 0, 0], "children": [3]},
            {"name": "End", "translation": [0.02, 0, 0]},
        ],
        "animations": [
            {"name": "bend",
             "samplers": [{"input": index["times"], "output": index["quarter"], "interpolation": "LINEAR"},
                          {"input": index["step_times"], "output": index["step"], "interpolation": "STEP"},
                          {"input": index["times"], "output": index["grow"]}],
             "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                          {"sampler": 1, "target": {"node": 0, "path": "translation"}},
                          {"sampler": 2, "target": {"node": 2, "path": "scale"}}]},
            {"name": "curl",
             "samplers": [{"input": index["times"], "output": index["cubic"], "interpolation": "CUBICSPLINE"}],
             "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}]},
        ],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(data) - buffer_length_cut}],
    }
    return gltf, data[:len(data) - buffer_length_cut]


def write_gltf(path, gltf, data):
    gltf = json.loads(json.dumps(gltf))
    gltf["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as out:
        json.dump(gltf, out, indent=1)
        out.write("\n")


def write_glb(path, gltf, data):
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(data), b"BIN\0") + data
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as out:
        out.write(struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)


def main():
    gltf, data = model()
    write_gltf(os.path.join(HERE, "gltf-animation", "finger.gltf"), gltf, data)
    write_gltf(os.path.join(HERE, "gltf-cubic", "finger.gltf"), gltf, data)
    write_glb(os.path.join(HERE, "gltf-binary", "finger.glb"), gltf, data)
    write_gltf(os.path.join(HERE, "error-gltf-animation", "finger.gltf"), gltf, data)
    short, short_data = model(buffer_length_cut=8)
    write_gltf(os.path.join(HERE, "error-gltf-buffer", "finger.gltf"), short, short_data)
    os.makedirs(os.path.join(HERE, "error-gltf-syntax"), exist_ok=True)
    with open(os.path.join(HERE, "error-gltf-syntax", "finger.gltf"), "w") as out:
        out.write('{"asset": {"version": "2.0"}, "nodes": [\n')


if __name__ == "__main__":
    main()
