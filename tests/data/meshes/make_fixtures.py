#!/usr/bin/env python3
"""Writes the small mesh fixtures of the reader tests (tests/unit/*_test.cpp) into this folder.

  python3 tests/data/meshes/make_fixtures.py

Every file except the glTF ones holds the same box: x in [1, 3], y in [-1, 2], z in [0, 4]
(volume 24), as 8 corners and 12 outward triangles (or 6 quads). Each format's file also
exercises what a reader must get right there: comments and face syntax in OBJ, extra
per-vertex values in OFF, extra properties, lists and both byte orders in PLY, both encodings
of STL.

nodes.gltf / nodes.glb: two nodes with meshes, named, with transforms, an embedded base64
buffer (the .glb: a BIN chunk), an interleaved (strided) accessor and a sparse one:
  node 0 "Carpal":  translation (0.1, 0, 0); mesh 0 = one primitive, the unit-cube corners
                    (0 or 0.01 in each coordinate), tightly packed
  node 1 "Phalanx": child of node 0; rotation 90 degrees about z, scale 2; mesh 1 =
                    primitive A: the 4 points of TETRA through an interleaved buffer view
                    (position + normal, byteStride 24), and primitive B: a sparse accessor
                    of 4 zero points whose entries 1, 2, 3 are set to SPARSE (so B adds
                    the origin and those three points)
  node 2 "Empty":   no mesh (not a bone)

skinned.fbx: an ASCII FBX 7.4 (centimetres: UnitScaleFactor 1) with a chain of limb nodes Base ->
Mid (10 cm along x) -> Tip (5 cm further), one mesh skinned to them and one rigid mesh:
  "Skin" (a Model of its own at the origin): two boxes, y and z in [-1, 1], x in [0, 10] and
                    [15, 20]; the first box's corners weigh Base 1, except those at x = 10, which
                    weigh Base 0.6 and Mid 0.4; the second box's weigh Tip 1 (Mid wins none)
  "Nail":           child of Mid at y = 3 cm, unskinned: the 4 points of TETRA in cm
So the bones are Base (the first box), Tip (the second) and Nail (in its node's frame); Tip, a
leaf bone, reaches 5 cm past its joint along x (mocap-to-vectors' End Site from the skin).

pebble.obj: 300 points on a bumpy, elongated closed surface (about 40 x 10 x 8, meant as mm),
irregular enough that no two candidate planes of hull-gen --max-vertices tie.
"""

import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

CORNERS = [(x, y, z) for z in (0, 4) for y in (-1, 2) for x in (1, 3)]
# Quads of the box (indices into CORNERS), counter-clockwise seen from outside.
QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
TRIANGLES = [t for q in QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]

TETRA = [(0.0, 0.0, 0.0), (0.01, 0.0, 0.0), (0.0, 0.02, 0.0), (0.0, 0.0, 0.03)]
SPARSE = [(-0.01, 0.0, 0.0), (0.0, -0.01, 0.0), (0.0, 0.0, -0.01)]


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(HERE, name), mode) as f:
        f.write(data)


def obj():
    lines = ["# the box, with the face syntaxes OBJ allows", "o box", "mtllib box.mtl"]
    lines += [f"v {x} {y} {z}" for x, y, z in CORNERS]
    lines += ["vt 0 0", "vn 0 0 1", "s off"]
    forms = ["{}", "{}/1", "{}//1", "{}/1/1"]
    for i, q in enumerate(QUADS[:-1]):
        lines.append("f " + " ".join(forms[i % 4].format(v + 1) for v in q))
    lines.append("f " + " ".join(str(v - 8) for v in QUADS[-1]))  # negative (relative) indices
    write("box.obj", "\n".join(lines) + "\n")


def off():
    lines = ["COFF", "# a colour after each vertex", f"{len(CORNERS)} {len(QUADS)} 0"]
    lines += [f"{x} {y} {z} 0.5 0.5 0.5 1" for x, y, z in CORNERS]
    lines += ["4 " + " ".join(map(str, q)) for q in QUADS]
    write("box.off", "\n".join(lines) + "\n")


def ply_header(encoding, coordinate_type, faces_first):
    vertex = [f"element vertex {len(CORNERS)}", f"property {coordinate_type} x", f"property {coordinate_type} y",
              f"property {coordinate_type} z", "property uchar red"]
    face = [f"element face {len(QUADS)}", "property list uchar int vertex_indices"]
    body = face + vertex if faces_first else vertex + face
    return "\n".join(["ply", f"format {encoding} 1.0", "comment the box"] + body + ["end_header"]) + "\n"


def ply():
    text = ply_header("ascii", "float", False)
    text += "".join(f"{x} {y} {z} 200\n" for x, y, z in CORNERS)
    text += "".join("4 " + " ".join(map(str, q)) + "\n" for q in QUADS)
    write("box_ascii.ply", text)
    data = ply_header("binary_little_endian", "float", False).encode()
    data += b"".join(struct.pack("<fffB", *c, 200) for c in CORNERS)
    data += b"".join(struct.pack("<B4i", 4, *q) for q in QUADS)
    write("box_le.ply", data)
    # Big-endian doubles, with the faces before the vertices: the reader must skip lists.
    data = ply_header("binary_big_endian", "double", True).encode()
    data += b"".join(struct.pack(">B4i", 4, *q) for q in QUADS)
    data += b"".join(struct.pack(">dddB", *c, 200) for c in CORNERS)
    write("box_be.ply", data)


def stl():
    lines = ["solid box"]
    for t in TRIANGLES:
        lines += ["  facet normal 0 0 0", "    outer loop"]
        lines += ["      vertex {} {} {}".format(*CORNERS[v]) for v in t]
        lines += ["    endloop", "  endfacet"]
    lines.append("endsolid box")
    write("box_ascii.stl", "\n".join(lines) + "\n")
    data = b"binary box".ljust(80, b" ") + struct.pack("<I", len(TRIANGLES))
    for t in TRIANGLES:
        data += struct.pack("<3f", 0, 0, 0)
        data += b"".join(struct.pack("<3f", *CORNERS[v]) for v in t)
        data += struct.pack("<H", 0)
    write("box_binary.stl", data)


def gltf_model():
    cube = [(x, y, z) for z in (0, 0.01) for y in (0, 0.01) for x in (0, 0.01)]
    buffer = b"".join(struct.pack("<3f", *p) for p in cube)                         # view 0: 96 bytes
    interleaved = b"".join(struct.pack("<3f3f", *p, 0, 0, 1) for p in TETRA)       # view 1: 96 bytes
    sparse_indices = struct.pack("<3H", 1, 2, 3) + b"\0\0"                          # view 2: 8 bytes
    sparse_values = b"".join(struct.pack("<3f", *p) for p in SPARSE)                # view 3: 36 bytes
    views, offset = [], 0
    for chunk, stride in ((buffer, None), (interleaved, 24), (sparse_indices, None), (sparse_values, None)):
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(chunk)}
        if stride:
            view["byteStride"] = stride
        views.append(view)
        offset += len(chunk)
    data = buffer + interleaved + sparse_indices + sparse_values
    model = {
        "asset": {"version": "2.0", "generator": "sinew tests/data/meshes/make_fixtures.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 2]}],
        "nodes": [
            {"name": "Carpal", "mesh": 0, "translation": [0.1, 0, 0], "children": [1]},
            {"name": "Phalanx", "mesh": 1, "rotation": [0, 0, 0.7071067811865476, 0.7071067811865476],
             "scale": [2, 2, 2]},
            {"name": "Empty"},
        ],
        "meshes": [
            {"primitives": [{"attributes": {"POSITION": 0}, "mode": 0}]},
            {"primitives": [{"attributes": {"POSITION": 1}, "mode": 0},
                            {"attributes": {"POSITION": 2}, "mode": 0}]},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
             "min": [0, 0, 0], "max": [0.01, 0.01, 0.01]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, 0], "max": [0.01, 0.02, 0.03]},
            {"componentType": 5126, "count": 4, "type": "VEC3", "min": [-0.01, -0.01, -0.01], "max": [0, 0, 0],
             "sparse": {"count": 3, "indices": {"bufferView": 2, "componentType": 5123},
                        "values": {"bufferView": 3}}},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": len(data)}],
    }
    return model, data


def gltf():
    model, data = gltf_model()
    model["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    write("nodes.gltf", json.dumps(model, indent=1) + "\n")
    model, data = gltf_model()
    text = json.dumps(model, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(data), b"BIN\0") + data
    write("nodes.glb", struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks)


def fbx_matrix(translation):
    x, y, z = translation
    return ",".join(str(v) for v in (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1))


def fbx_array(name, values):
    return f"\t\t{name}: *{len(values)} {{\n\t\t\ta: {','.join(str(v) for v in values)}\n\t\t}}\n"


def fbx_model(uid, name, kind, translation):
    x, y, z = translation
    return f'''\tModel: {uid}, "Model::{name}", "{kind}" {{
\t\tVersion: 232
\t\tProperties70:  {{
\t\t\tP: "Lcl Translation", "Lcl Translation", "", "A",{x},{y},{z}
\t\t}}
\t}}
'''


def fbx_geometry(uid, points, polygons):
    """A Mesh geometry: the last index of each polygon written as -(index + 1), as FBX does."""
    indices = [i if k < len(p) - 1 else -i - 1 for p in polygons for k, i in enumerate(p)]
    return (f'\tGeometry: {uid}, "Geometry::", "Mesh" {{\n'
            + fbx_array("Vertices", [c for p in points for c in p])
            + fbx_array("PolygonVertexIndex", indices) + "\t\tGeometryVersion: 124\n\t}\n")


def fbx_cluster(uid, bone, weights, bone_at):
    """A skin cluster: the vertices `weights` {index: weight} bound to `bone`, at `bone_at` in the
    bind pose (TransformLink); Transform takes the mesh (at the origin) into the bone's frame, as
    Blender's exporter writes it (and assimp reads it as the bone's offset matrix)."""
    return (f'\tDeformer: {uid}, "SubDeformer::{bone}", "Cluster" {{\n\t\tVersion: 100\n'
            + fbx_array("Indexes", list(weights)) + fbx_array("Weights", list(weights.values()))
            + f"\t\tTransform: *16 {{\n\t\t\ta: {fbx_matrix(tuple(-c for c in bone_at))}\n\t\t}}\n"
            + f"\t\tTransformLink: *16 {{\n\t\t\ta: {fbx_matrix(bone_at)}\n\t\t}}\n\t}}\n")


def fbx():
    box = lambda x0, x1: [(x, y, z) for x in (x0, x1) for y in (-1, 1) for z in (-1, 1)]
    skin_points = box(0, 10) + box(15, 20)
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    skin_polygons = [q for offset in (0, 8) for q in [tuple(i + offset for i in q) for q in quads]]
    tetra = [tuple(100 * c for c in p) for p in TETRA]
    objects = (fbx_model(2001, "Base", "LimbNode", (0, 0, 0)) + fbx_model(2002, "Mid", "LimbNode", (10, 0, 0))
               + fbx_model(2003, "Tip", "LimbNode", (5, 0, 0)) + fbx_model(2004, "Nail", "Mesh", (0, 3, 0))
               + fbx_model(2005, "Skin", "Mesh", (0, 0, 0))
               + fbx_geometry(1004, tetra, [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)])
               + fbx_geometry(1005, skin_points, skin_polygons)
               + '\tDeformer: 6000, "Deformer::", "Skin" {\n\t\tVersion: 101\n\t}\n'
               + fbx_cluster(6001, "Base", {0: 1, 1: 1, 2: 1, 3: 1, 4: 0.6, 5: 0.6, 6: 0.6, 7: 0.6}, (0, 0, 0))
               + fbx_cluster(6002, "Mid", {4: 0.4, 5: 0.4, 6: 0.4, 7: 0.4}, (10, 0, 0))
               + fbx_cluster(6003, "Tip", {i: 1 for i in range(8, 16)}, (15, 0, 0)))
    links = [(2001, 0), (2002, 2001), (2003, 2002), (2004, 2002), (2005, 0), (1004, 2004), (1005, 2005),
             (6000, 1005), (6001, 6000), (6002, 6000), (6003, 6000), (2001, 6001), (2002, 6002), (2003, 6003)]
    write("skinned.fbx", f'''; FBX 7.4.0 project file
; written by sinew's tests/data/meshes/make_fixtures.py
FBXHeaderExtension:  {{
\tFBXHeaderVersion: 1003
\tFBXVersion: 7400
\tCreator: "sinew make_fixtures.py"
}}
GlobalSettings:  {{
\tVersion: 1000
\tProperties70:  {{
\t\tP: "UnitScaleFactor", "double", "Number", "",1
\t}}
}}
Objects:  {{
{objects}}}
Connections:  {{
''' + "".join(f'\tC: "OO",{child},{parent}\n' for child, parent in links) + "}\n")


def pebble():
    state = 12345

    def uniform():  # a fixed linear congruential generator: the same file on every machine
        nonlocal state
        state = (1103515245 * state + 12345) % 2**31
        return state / 2**31

    lines = ["# a bumpy, elongated pebble (mm): tests/data/meshes/make_fixtures.py"]
    for _ in range(300):
        z = 2 * uniform() - 1
        angle = 2 * math.pi * uniform()
        s = math.sqrt(1 - z * z)
        x, y = s * math.cos(angle), s * math.sin(angle)
        r = 1 + 0.12 * math.sin(3 * angle) * z + 0.04 * uniform()
        lines.append(f"v {20 * r * z:.4f} {5 * r * x:.4f} {4 * r * y:.4f}")
    write("pebble.obj", "\n".join(lines) + "\n")


if __name__ == "__main__":
    obj()
    off()
    ply()
    stl()
    gltf()
    fbx()
    pebble()
