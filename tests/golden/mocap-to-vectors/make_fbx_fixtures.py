#!/usr/bin/env python3
"""Writes the FBX fixtures of the mocap-to-vectors golden tests (plain Python 3).

  python3 tests/golden/mocap-to-vectors/make_fbx_fixtures.py

An ASCII FBX 7.4 file (assimp reads ASCII and binary FBX alike; assimp's own FBX export does
not read back, so the fixture is written here by hand): a chain of limb nodes Base -> Mid ->
Tip -> End, 10, 5 and 2 cm apart along x (UnitScaleFactor 1: centimetres), with two
animation stacks, each one second long:
  "bend": Mid's Lcl Rotation z keyed 0, 45, 90 degrees at 0, 0.5, 1 s;
  "lift": Base's Lcl Translation y keyed 0, 10 cm at 0, 1 s.
Written as fbx-animation/chain.fbx and fbx-second-animation/chain.fbx, with a copy for the
unknown-animation error case, a cut one for the broken-file case, one whose Base has a
property of type KTime, on which assimp 5.2 aborts (error-fbx-model-property), one whose Mid
is connected to itself, on which assimp's converter recurses until its stack overflows
(error-fbx-connection-cycle): both refused before assimp reads them;
fbx-rest-pose/chain.fbx, the same chain without the stacks; and copies of the first, the
KTime and the cycle files for the cases that write them as binary FBX before reading them
(fbx-binary-animation, error-binary-fbx-model-property, error-binary-fbx-connection-cycle, with
tests/data/fbx/fbx_to_binary.py).
"""

import os

HERE = os.path.dirname(os.path.abspath(__file__))
TICKS = 46186158000  # FBX time units per second


def model(uid, name, translation):
    x, y, z = translation
    return f'''	NodeAttribute: {uid + 5000}, "NodeAttribute::", "LimbNode" {{
		TypeFlags: "Skeleton"
	}}
	Model: {uid}, "Model::{name}", "LimbNode" {{
		Version: 232
		Properties70:  {{
			P: "Lcl Translation", "Lcl Translation", "", "A",{x},{y},{z}
		}}
	}}
'''


def curve(uid, keys):
    times = ",".join(str(round(t * TICKS)) for t, _ in keys)
    values = ",".join(repr(float(v)) for _, v in keys)
    return f'''	AnimationCurve: {uid}, "AnimCurve::", "" {{
		Default: 0
		KeyVer: 4008
		KeyTime: *{len(keys)} {{
			a: {times}
		}}
		KeyValueFloat: *{len(keys)} {{
			a: {values}
		}}
		KeyAttrFlags: *1 {{
			a: 24836
		}}
		KeyAttrDataFloat: *4 {{
			a: 0,0,218434821,0
		}}
		KeyAttrRefCount: *1 {{
			a: {len(keys)}
		}}
	}}
'''


def stack(uid, name, node, prop, curves):
    """An animation stack moving `prop` of `node`: curves {axis: keys}."""
    kind = "R" if "Rotation" in prop else "T"
    objects = f'''	AnimationStack: {uid}, "AnimStack::{name}", "" {{
		Properties70:  {{
			P: "LocalStop", "KTime", "Time", "",{TICKS}
			P: "ReferenceStop", "KTime", "Time", "",{TICKS}
		}}
	}}
	AnimationLayer: {uid + 1}, "AnimLayer::BaseLayer", "" {{
	}}
	AnimationCurveNode: {uid + 2}, "AnimCurveNode::{kind}", "" {{
		Properties70:  {{
			P: "d|X", "Number", "", "A",0
			P: "d|Y", "Number", "", "A",0
			P: "d|Z", "Number", "", "A",0
		}}
	}}
'''
    links = f'''	C: "OO",{uid + 1},{uid}
	C: "OO",{uid + 2},{uid + 1}
	C: "OP",{uid + 2},{node}, "{prop}"
'''
    for i, axis in enumerate("XYZ"):
        objects += curve(uid + 3 + i, curves.get(axis, [(0, 0), (1, 0)]))
        links += f'\tC: "OP",{uid + 3 + i},{uid + 2}, "d|{axis}"\n'
    return objects, links


def fbx(animated=True):
    nodes = [(2001, "Base", (0, 0, 0), 0), (2002, "Mid", (10, 0, 0), 2001), (2003, "Tip", (5, 0, 0), 2002),
             (2004, "End", (2, 0, 0), 2003)]
    objects = "".join(model(uid, name, t) for uid, name, t, _ in nodes)
    links = "".join(f'\tC: "OO",{uid + 5000},{uid}\n\tC: "OO",{uid},{parent}\n' for uid, _, _, parent in nodes)
    bend = stack(3001, "bend", 2002, "Lcl Rotation", {"Z": [(0, 0), (0.5, 45), (1, 90)]})
    lift = stack(4001, "lift", 2001, "Lcl Translation", {"Y": [(0, 0), (1, 10)]})
    if animated:
        objects += bend[0] + lift[0]
        links += bend[1] + lift[1]
    return f'''; FBX 7.4.0 project file
; written by sinew's tests/golden/mocap-to-vectors/make_fbx_fixtures.py
FBXHeaderExtension:  {{
	FBXHeaderVersion: 1003
	FBXVersion: 7400
	Creator: "sinew make_fbx_fixtures.py"
}}
GlobalSettings:  {{
	Version: 1000
	Properties70:  {{
		P: "UpAxis", "int", "Integer", "",1
		P: "UpAxisSign", "int", "Integer", "",1
		P: "FrontAxis", "int", "Integer", "",2
		P: "FrontAxisSign", "int", "Integer", "",1
		P: "CoordAxis", "int", "Integer", "",0
		P: "CoordAxisSign", "int", "Integer", "",1
		P: "UnitScaleFactor", "double", "Number", "",1
		P: "TimeMode", "enum", "", "",6
	}}
}}
Objects:  {{
{objects}}}
Connections:  {{
{links}}}
'''


def main():
    text = fbx()
    for case in ("fbx-animation", "fbx-second-animation", "error-fbx-animation", "fbx-binary-animation"):
        os.makedirs(os.path.join(HERE, case), exist_ok=True)
        with open(os.path.join(HERE, case, "chain.fbx"), "w") as out:
            out.write(text)
    os.makedirs(os.path.join(HERE, "fbx-rest-pose"), exist_ok=True)
    with open(os.path.join(HERE, "fbx-rest-pose", "chain.fbx"), "w") as out:
        out.write(fbx(animated=False))
    os.makedirs(os.path.join(HERE, "error-fbx-broken"), exist_ok=True)
    with open(os.path.join(HERE, "error-fbx-broken", "chain.fbx"), "w") as out:
        out.write(text[: text.index("Connections")] + "Connections:  {\n\tC: \"OO\",\n")
    base = text.index("Properties70:  {", text.index('"Model::Base"')) + len("Properties70:  {")
    for case in ("error-fbx-model-property", "error-binary-fbx-model-property"):
        os.makedirs(os.path.join(HERE, case), exist_ok=True)
        with open(os.path.join(HERE, case, "chain.fbx"), "w") as out:
            out.write(text[:base] + f'\n\t\t\tP: "Stop", "KTime", "Time", "",{TICKS}' + text[base:])
    for case in ("error-fbx-connection-cycle", "error-binary-fbx-connection-cycle"):
        os.makedirs(os.path.join(HERE, case), exist_ok=True)
        with open(os.path.join(HERE, case, "chain.fbx"), "w") as out:
            out.write(text.replace('\tC: "OO",2003,2002\n', '\tC: "OO",2003,2002\n\tC: "OO",2002,2002\n'))


if __name__ == "__main__":
    main()
