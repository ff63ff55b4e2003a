#!/usr/bin/env python3
"""Loads a replay GLB in three.js in headless Chromium and checks what three.js plays.

    check_viewer.py REPLAY.glb --rig RIG --tip-path TIP.csv [--capture CAPTURE.vec]
                    --screenshot OUT.png

Serves tests/viewer/replay_viewer.html, three.js (fetched once from the npm registry, pinned by
its integrity hash, into ~/.cache/sinew/three-VERSION: scripts/threejs.py) and the GLB on a local
port, runs Chromium on it and judges the page's report against sinew's own outputs, which the
GLB is not read for:
- every rig body is a node of its name, a three.js Bone (a joint of the file's skin), hung from
  the body its rig joint names as parent, with its hull as a mesh;
- the clip plays at one key time per row of the tip path, and at each of them the rig's end
  effectors (their body's node times the rig's point on it) are where simulate's tip path puts
  them;
- with --capture, a translucent ghost node per captured bone, starting at the bone's joint and
  pointing along it at every frame;
- the drawn frame shows hull-coloured pixels and, with a ghost, ghost-coloured ones.
Prints what it measured; exits 1 naming each failed check.
"""

import argparse
import http.server
import json
import math
import shutil
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
from threejs import three_js  # noqa: E402  (scripts/threejs.py: the pinned three.js)

POSITION_TOLERANCE = 1e-4  # m: float32 keys of a hand-sized scene are good to about 1e-7 m
DIRECTION_TOLERANCE = 1e-3  # rad
WIDTH, HEIGHT = 960, 720


def read_rig(path):
    """Bodies (in order), each body's parent, and the end effectors (name, body, point)."""
    bodies, parent, effectors, item = [], {}, [], None
    for line in Path(path).read_text().splitlines():
        line = line.strip()
        if line in ("<body>", "<joint>", "<endeffector>"):
            item = {"kind": line}
        elif line in ("</body>", "</joint>", "</endeffector>") and item is not None:
            if item["kind"] == "<body>":
                bodies.append(item["name"])
            elif item["kind"] == "<joint>":
                parent[item["child"]] = item["parent"]
            else:
                effectors.append((item["name"], item["body"], [float(v) for v in item["position"].split()]))
            item = None
        elif item is not None and "=" in line and not line.startswith("<"):
            key, value = line.split("=", 1)
            item.setdefault(key, value)
    return bodies, parent, effectors


def read_tip_path(path, effectors):
    """Per row of the tip path: each end effector's point, in the rig's order."""
    lines = Path(path).read_text().splitlines()
    rows = [[float(v) for v in line.split(",")] for line in lines[1:] if line]
    return [[row[2 + 3 * e: 5 + 3 * e] for e in range(len(effectors))] for row in rows]


def read_capture(path):
    """Per frame, per chain vector: (pos, coords) in metres, in file order."""
    text = Path(path).read_text()
    scale = {"<unit=m>": 1.0, "<unit=cm>": 0.01, "<unit=mm>": 0.001}
    unit = next((s for tag, s in scale.items() if tag in text), 0.01)
    frames, tokens = [], text.split()
    for i, token in enumerate(tokens):
        if token.startswith("<frame="):
            frames.append([])
        elif token == "<coords>":
            coords = [float(v) * unit for v in tokens[i + 1:i + 4]]
        elif token == "<pos>":
            frames[-1].append(([float(v) * unit for v in tokens[i + 1:i + 4]], coords))
    chains = []  # the ghost's node names: capture.ID.K, ids from 0 where the file has none
    chain, k = -1, 0
    for i, token in enumerate(tokens):
        if token.startswith("<frame=") and chains:
            break
        if token == "<vectorchain>":
            chain, k = chain + 1, 0
            if i + 1 < len(tokens) and tokens[i + 1].startswith("<id="):
                chain = int(tokens[i + 1][4:-1])
        elif token == "<vector>":
            chains.append(f"capture.{chain}.{k}")
            k += 1
    return chains, frames


def run_page(glb, probe, screenshot):
    """Serves the page and runs Chromium on it; the page's report (it POSTs to /result)."""
    chromium = shutil.which("chromium") or sys.exit("check_viewer: chromium not found (apt-get install chromium)")
    reports = []

    class Handler(http.server.SimpleHTTPRequestHandler):
        def do_POST(self):
            reports.append(json.loads(self.rfile.read(int(self.headers["Content-Length"]))))
            self.send_response(204)
            self.end_headers()

        def log_message(self, *args):
            pass

    with tempfile.TemporaryDirectory() as site:
        site = Path(site)
        shutil.copy(Path(__file__).with_name("replay_viewer.html"), site / "index.html")
        shutil.copytree(three_js(), site / "three")
        shutil.copy(glb, site / "replay.glb")
        (site / "probe.json").write_text(json.dumps(probe))
        server = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                                 lambda *a, **k: Handler(*a, directory=str(site), **k))
        threading.Thread(target=server.serve_forever, daemon=True).start()
        with tempfile.TemporaryDirectory() as profile:
            command = [chromium, "--headless=new", "--no-sandbox", "--no-first-run", f"--user-data-dir={profile}",
                       "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--hide-scrollbars",
                       f"--window-size={WIDTH},{HEIGHT}", "--virtual-time-budget=60000",
                       f"--screenshot={Path(screenshot).resolve()}",
                       f"http://127.0.0.1:{server.server_address[1]}/index.html"]
            done = subprocess.run(command, capture_output=True, text=True, timeout=300)
        server.shutdown()
    if not reports:
        sys.exit(f"check_viewer: the page reported nothing (chromium exit {done.returncode}):\n{done.stderr[-3000:]}")
    return reports[0]


def distance(a, b):
    return math.dist(a, b)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("glb")
    parser.add_argument("--rig", required=True)
    parser.add_argument("--tip-path", required=True)
    parser.add_argument("--capture")
    parser.add_argument("--screenshot", required=True)
    args = parser.parse_args()

    bodies, parent, effectors = read_rig(args.rig)
    tips = read_tip_path(args.tip_path, effectors)
    ghost, capture = read_capture(args.capture) if args.capture else ([], [])
    points = [{"node": body, "local": p} for _, body, p in effectors]
    points += [{"node": name, "local": local} for name in ghost for local in ([0, 0, 0], [0, 1, 0])]
    report = run_page(args.glb, {"glb": "replay.glb", "points": points, "width": WIDTH, "height": HEIGHT},
                      args.screenshot)
    if "failed" in report:
        sys.exit(f"check_viewer: three.js failed on {args.glb}: {report['failed']}")

    failures = []

    def check(ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            failures.append(what)

    print(f"three.js r{report['three']}, {report['webgl']}")
    check(not report["errors"], f"no errors in the page {report['errors']}")
    nodes = {node["name"]: node for node in report["nodes"]}
    for body in bodies:
        node = nodes.get(body)
        check(node is not None and node["bone"] and node["meshes"] == 1 and node["parent"] == parent.get(body),
              f"body {body}: a Bone with its hull, under {parent.get(body)} (three.js: {node})")
    check(len(report["clips"]) == 1, f"one animation clip ({report['clips']})")
    check(len(report["times"]) == len(tips), f"{len(report['times'])} key times, one per tip path row ({len(tips)})")

    frames = min(len(report["times"]), len(tips))
    worst = 0.0
    for e, (name, _, _) in enumerate(effectors):
        world = report["points"][e]["world"]
        error = max((distance(world[f], tips[f][e]) for f in range(frames)), default=math.inf)
        worst = max(worst, error)
        check(error <= POSITION_TOLERANCE, f"end effector {name} where the tip path has it: worst {error:.2e} m "
              f"over {frames} frames")

    for g, name in enumerate(ghost):
        node = nodes.get(name)
        check(node is not None and node["transparent"] and not node["bone"],
              f"ghost {name}: a translucent node, not a joint ({node})")
        start = report["points"][len(effectors) + 2 * g]["world"]
        along = report["points"][len(effectors) + 2 * g + 1]["world"]
        position_error = direction_error = 0.0
        for f in range(len(report["times"])):
            if start[f] is None:
                position_error = direction_error = math.inf
                break
            pos, coords = capture[min(f, len(capture) - 1)][g]
            axis = [a - s for a, s in zip(along[f], start[f])]
            cosine = sum(a * c for a, c in zip(axis, coords)) / (math.hypot(*axis) * math.hypot(*coords))
            position_error = max(position_error, distance(start[f], pos))
            direction_error = max(direction_error, math.acos(max(-1.0, min(1.0, cosine))))
        check(position_error <= POSITION_TOLERANCE and direction_error <= DIRECTION_TOLERANCE,
              f"ghost {name} on its captured bone: worst {position_error:.2e} m, {direction_error:.2e} rad")

    pixels = report["pixels"]
    share = {kind: pixels[kind] / (pixels["width"] * pixels["height"]) for kind in ("bone", "ghost", "background")}
    print(f"drawn frame {pixels['width']}x{pixels['height']}: hulls {share['bone']:.1%}, ghost {share['ghost']:.2%}, "
          f"background {share['background']:.1%}; screenshot {args.screenshot}")
    check(share["bone"] >= 0.01, "the hulls are drawn (≥ 1% of the frame)")
    if ghost:
        check(pixels["ghost"] >= 50, "the ghost is drawn (≥ 50 pixels)")
    check(Path(args.screenshot).is_file() and Path(args.screenshot).stat().st_size > 0, "Chromium wrote the screenshot")
    if failures:
        sys.exit(f"check_viewer: {len(failures)} check(s) failed on {args.glb}")


if __name__ == "__main__":
    try:
        main()
    except OSError as e:
        sys.exit(f"check_viewer: {e.filename}: {e.strerror}")
