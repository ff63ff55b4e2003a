#!/usr/bin/env python3
"""Checks a batch's report page (scripts/batch-report) against the batch's own reports.

    check_report.py REPORT_DIR --batch BATCH [--groups G,...] [--clips C,...]
                    [--trained GROUP=CLIP,...]... [--browser --screenshot OUT.png]

Reads the batch's simulate reports itself (not through batch-report's code) and checks that
the page's numbers are theirs: per clip and group each fingertip error, the baseline's, the
effort and each joint's bend error as the report has it; per group the medians over the clips
it was not trained on (to the page's 2 decimals), the clips that beat the baseline, the clips
trained on and the training time. Checks that every plot the page shows is the batch's file and
every replay it plays is the batch's GLB, byte for byte.

With --browser, opens the page from file:// in headless Chromium (driven over the DevTools
protocol on a pipe; no server, no flag that loosens file access) and checks that it loads
without a console error or an uncaught exception, that the numbers are the same in the page as
Chromium built it, that every plot image loads (naturalWidth > 0), and that the viewer loads
each group's first replay, plays it (its frame moves on) and draws it (hull-coloured pixels),
keeping a screenshot. Prints what it measured; exits 1 naming each failed check.
"""

import argparse
import base64
import fcntl
import html.parser
import json
import os
import re
import select
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

MEDIAN_TOLERANCE = 0.005 + 1e-9  # the page shows medians to 2 decimals
WIDTH, HEIGHT = 1600, 1000


def report_lines(path):
    """A simulate report's 'what value unit' lines as {what: (value, unit)}; None for another report."""
    lines = path.read_text().splitlines()
    if not lines or not lines[0].startswith("tracking error of the replay"):
        return None
    return {f[0]: (f[1], f[2]) for f in (line.split("\t") for line in lines[2:]) if len(f) == 3}


def median(numbers):
    """The median, or the page's dash where there are no numbers."""
    return statistics.median(numbers) if numbers else "–"


def expected_cells(batch, groups, clips, trained):
    """What the page must show: {(group, clip or '', key): value}, numbers as floats."""
    expected = {}
    for group in groups:
        folder = batch / group
        names = sorted(p.name[:-len(".report")] for p in folder.glob("*.report"))
        names = [n for n in names if "." not in n and (clips is None or n in clips)
                 and report_lines(folder / f"{n}.report") is not None]
        mine = {n: report_lines(folder / f"{n}.report") for n in names}
        constant = {n: report_lines(folder / f"{n}.constant.report") for n in names
                    if (folder / f"{n}.constant.report").is_file()}
        joints = [w for w, (_, unit) in mine[names[0]].items() if unit == "degrees"
                  and w not in ("start_bend", "reachable_bend")]
        for n in names:
            for what in ["fingertip", "fingertip_to_reachable", "mean_activation"] + joints:
                expected[(group, n, what)] = float(mine[n][what][0])
            for what in ["fingertip", "fingertip_to_reachable"]:
                if n in constant:
                    expected[(group, n, f"constant:{what}")] = float(constant[n][what][0])
        unseen = [n for n in names if n not in trained.get(group, [])]
        for what in ["fingertip", "fingertip_to_reachable", "mean_activation"]:
            expected[(group, "", f"median:{what}")] = median([float(mine[n][what][0]) for n in unseen])
            if constant and what != "mean_activation":
                expected[(group, "", f"median:constant:{what}")] = median(
                    [float(constant[n][what][0]) for n in unseen if n in constant])
        if constant:
            expected[(group, "", "beats_constant")] = sum(
                1 for n in unseen if n in constant and float(mine[n]["fingertip"][0]) < float(constant[n]["fingertip"][0]))
        expected[(group, "", "clips")] = len(unseen)
        expected[(group, "", "trained")] = ", ".join(trained.get(group, [])) or "–"
        seconds = folder / "training.seconds"
        expected[(group, "", "training_seconds")] = float(seconds.read_text()) if seconds.is_file() else "–"
    return expected


class PageCells(html.parser.HTMLParser):
    """The page's numbered cells (data-key), its images' sources and its replays, from its HTML."""

    def __init__(self):
        super().__init__()
        self.cells, self.images, self.replays, self.open = [], [], [], None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if "data-key" in attrs:
            self.open = {"group": attrs.get("data-group", ""), "clip": attrs.get("data-clip", ""),
                         "key": attrs["data-key"], "text": ""}
            self.cells.append(self.open)
        if tag == "img":
            self.images.append(attrs["src"])
        if tag == "button" and "data-replay" in attrs:
            self.replays.append(attrs["data-replay"])

    def handle_data(self, data):
        if self.open is not None:
            self.open["text"] += data

    def handle_endtag(self, tag):
        self.open = None


def compare(cells, expected, check, where):
    """The page's cells against the expected values, each way."""
    found = {}
    for c in cells:
        found[(c["group"], c["clip"], c["key"])] = c["text"].strip()
    wrong = []
    for key, value in expected.items():
        text = found.get(key)
        if text is None:
            wrong.append(f"{key} missing (expected {value})")
        elif isinstance(value, str):
            if text != str(value):
                wrong.append(f"{key}: {text!r}, the reports {value!r}")
        else:
            tolerance = MEDIAN_TOLERANCE if key[2].startswith("median:") else 0.0
            try:
                ok = abs(float(text) - value) <= tolerance
            except ValueError:
                ok = False
            if not ok:
                wrong.append(f"{key}: {text}, the reports {value}")
    extra = [key for key in found if key not in expected]
    check(not wrong and not extra, f"{where}: the {len(expected)} numbers are the reports' "
          f"({len(wrong)} wrong or missing, {len(extra)} not in the reports) {wrong[:5]} {extra[:5]}")


class Chromium:
    """Headless Chromium on the DevTools protocol over a pipe (--remote-debugging-pipe: messages
    of JSON ended by NUL, commands on its fd 3, answers and events on its fd 4)."""

    def __init__(self, profile):
        chromium = shutil.which("chromium") or sys.exit("check_report: chromium not found (apt-get install chromium)")
        # The pipes' ends above fd 4, so that putting Chromium's on 3 and 4 clobbers none of them.
        to_chromium, self.commands, self.answers, from_chromium = (
            fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10) for fd in (*os.pipe(), *os.pipe()))

        def pipes():
            os.dup2(to_chromium, 3)
            os.dup2(from_chromium, 4)

        self.process = subprocess.Popen(
            [chromium, "--headless=new", "--no-sandbox", "--no-first-run", f"--user-data-dir={profile}",
             "--remote-debugging-pipe", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
             "--hide-scrollbars", f"--window-size={WIDTH},{HEIGHT}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=pipes, close_fds=False)
        os.close(to_chromium)
        os.close(from_chromium)
        self.next_id, self.buffer, self.events, self.session = 0, b"", [], None
        page = next(t for t in self.send("Target.getTargets")["targetInfos"] if t["type"] == "page")
        self.session = self.send("Target.attachToTarget", targetId=page["targetId"], flatten=True)["sessionId"]

    def message(self, timeout):
        """The next message from Chromium."""
        while b"\0" not in self.buffer:
            ready, _, _ = select.select([self.answers], [], [], timeout)
            chunk = os.read(self.answers, 1 << 20) if ready else b""
            if not chunk:
                raise RuntimeError("Chromium did not answer" if not ready else "Chromium closed the pipe")
            self.buffer += chunk
        text, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(text)

    def send(self, method, timeout=120, **params):
        """Sends a command (to the page, once attached) and returns its result; events go to self.events."""
        self.next_id += 1
        command = {"id": self.next_id, "method": method, "params": params}
        if self.session:
            command["sessionId"] = self.session
        os.write(self.commands, json.dumps(command).encode() + b"\0")
        while True:
            message = self.message(timeout)
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message["result"]
            self.events.append(message)

    def wait_for(self, method, timeout=120):
        """Waits for an event."""
        while not any(e.get("method") == method for e in self.events):
            self.events.append(self.message(timeout))

    def evaluate(self, expression, timeout=120):
        """A JavaScript expression's value in the page (awaited where it is a promise)."""
        result = self.send("Runtime.evaluate", timeout=timeout, expression=expression, awaitPromise=True,
                           returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression[:80]}...: {result['exceptionDetails']}")
        return result["result"].get("value")

    def errors(self):
        """The console's errors and the uncaught exceptions so far."""
        found = []
        for e in self.events:
            params = e.get("params", {})
            if e.get("method") == "Runtime.exceptionThrown":
                found.append(params["exceptionDetails"].get("exception", {}).get("description")
                             or params["exceptionDetails"]["text"])
            elif e.get("method") == "Runtime.consoleAPICalled" and params["type"] in ("error", "assert"):
                found.append(" ".join(str(a.get("value", a.get("description"))) for a in params["args"]))
            elif e.get("method") == "Log.entryAdded" and params["entry"]["level"] == "error":
                found.append(f"{params['entry']['text']} {params['entry'].get('url', '')}")
        return found

    def close(self):
        self.process.kill()
        self.process.wait()


# The viewer's drawn frame, counted as check_viewer.py counts it: hull-coloured (warm) and
# ghost-coloured (bluish) pixels; and the translucent meshes (the ghost's) in the scene.
COUNT_PIXELS = """(() => {
  const viewer = window.replayViewer;
  viewer.render();
  const gl = viewer.renderer.getContext();
  const width = gl.drawingBufferWidth, height = gl.drawingBufferHeight;
  const pixels = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  const counts = { width, height, bone: 0, ghost: 0, ghostMeshes: 0 };
  viewer.scene.traverse((o) => { if (o.isMesh && o.material.transparent) counts.ghostMeshes += 1; });
  for (let i = 0; i < pixels.length; i += 4) {
    const r = pixels[i], g = pixels[i + 1], b = pixels[i + 2];
    if (Math.max(r, g, b) < 40) continue;
    if (b > r + 12) counts.ghost += 1;
    else if (r > b + 8) counts.bone += 1;
  }
  return counts;
})()"""


def check_in_browser(index, expected, first_replays, screenshot, check):
    """The page in headless Chromium from file://: no errors, the numbers, the plots, the viewer."""
    with tempfile.TemporaryDirectory() as profile:
        browser = Chromium(profile)
        try:
            for domain in ("Runtime", "Log", "Page"):
                browser.send(f"{domain}.enable")
            start = time.monotonic()
            browser.send("Page.navigate", url=index.resolve().as_uri())
            browser.wait_for("Page.loadEventFired")
            loaded = time.monotonic() - start
            # The first replay, which the page loads on opening.
            browser.evaluate("new Promise((done) => { const wait = () => window.replayViewer?.state().id ? done() "
                             ": setTimeout(wait, 50); wait(); })", timeout=120)
            shown = time.monotonic() - start
            print(f"page loaded from file:// in {loaded:.2f} s, its first replay shown after {shown:.2f} s")
            cells = browser.evaluate("[...document.querySelectorAll('[data-key]')].map((e) => ({ group: "
                                     "e.dataset.group ?? '', clip: e.dataset.clip ?? '', key: e.dataset.key, "
                                     "text: e.textContent }))")
            compare(cells, expected, check, "in Chromium")
            images = browser.evaluate("Promise.all([...document.images].map((img) => { img.loading = 'eager'; "
                                      "return img.decode().then(() => null, () => null).then(() => "
                                      "({ src: img.getAttribute('src'), width: img.naturalWidth })); }))")
            broken = [i["src"] for i in images if i["width"] <= 0]
            check(images and not broken, f"every plot loads: {len(images) - len(broken)} of {len(images)} images "
                  f"with naturalWidth > 0 {broken[:5]}")
            for replay in first_replays:
                began = time.monotonic()
                browser.evaluate(f"window.replayViewer.load({json.dumps(replay)})")
                took = time.monotonic() - began
                browser.evaluate("window.replayViewer.play()")
                before = browser.evaluate("window.replayViewer.state()")
                browser.evaluate("new Promise((done) => setTimeout(done, 1500))")
                after = browser.evaluate("window.replayViewer.state()")
                pixels = browser.evaluate(COUNT_PIXELS)
                share = pixels["bone"] / (pixels["width"] * pixels["height"])
                check(after["id"] == replay and after["playing"] and after["frame"] != before["frame"],
                      f"the viewer plays {replay}: loaded in {took:.2f} s, {after['frames']} frames, "
                      f"frame {before['frame']} then {after['frame']} 1.5 s later")
                check(share >= 0.005 and pixels["ghostMeshes"] > 0,
                      f"the viewer draws {replay}: hulls {share:.1%} of {pixels['width']}x{pixels['height']}, "
                      f"the capture's ghost ({pixels['ghostMeshes']} translucent meshes) {pixels['ghost']} pixels")
            Path(screenshot).parent.mkdir(parents=True, exist_ok=True)
            Path(screenshot).write_bytes(base64.b64decode(browser.send("Page.captureScreenshot", format="png")["data"]))
            check(Path(screenshot).stat().st_size > 0, f"screenshot {screenshot}")
            errors = browser.errors()
            check(not errors, f"no console errors or uncaught exceptions {errors[:5]}")
        finally:
            browser.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("report", type=Path, help="the page's folder (holding index.html)")
    parser.add_argument("--batch", type=Path, required=True)
    parser.add_argument("--groups")
    parser.add_argument("--clips")
    parser.add_argument("--trained", action="append", default=[])
    parser.add_argument("--browser", action="store_true", help="also in headless Chromium")
    parser.add_argument("--screenshot", help="with --browser: where the screenshot goes")
    args = parser.parse_args()
    if args.browser and not args.screenshot:
        parser.error("--browser needs --screenshot")

    groups = args.groups.split(",") if args.groups else sorted(
        p.name for p in args.batch.iterdir() if p.is_dir() and p.resolve() != args.report.resolve()
        and any(report_lines(r) is not None for r in p.glob("*.report") if r.name.count(".") == 1))
    clips = set(args.clips.split(",")) if args.clips else None
    trained = {g: c.split(",") for g, _, c in (spec.partition("=") for spec in args.trained)}
    expected = expected_cells(args.batch, groups, clips, trained)

    failures = []

    def check(ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            failures.append(what)

    index = args.report / "index.html"
    page = PageCells()
    page.feed(index.read_text())
    compare(page.cells, expected, check, "index.html")
    plots = [(src, re.fullmatch(r"plots/([^/]+)/(.+)", src)) for src in page.images]
    same = [src for src, m in plots if m and (args.report / src).read_bytes() == (args.batch / m[1] / m[2]).read_bytes()]
    check(len(same) == len(plots) > 0, f"every plot is the batch's: {len(same)} of {len(plots)}")
    replays = [r for r in page.replays if re.fullmatch(
        r'sinewReplay\("([^"]+)", "([^"]*)"\);\n', (args.report / "replays" / f"{r}.js").read_text())[2].encode()
        == base64.b64encode((args.batch / f"{r}.glb").read_bytes())]
    check(len(replays) == len(page.replays) > 0, f"every replay is the batch's GLB: {len(replays)} of "
          f"{len(page.replays)}")
    if args.browser:
        first = [next(r for r in page.replays if r.startswith(f"{g}/")) for g in groups
                 if any(r.startswith(f"{g}/") for r in page.replays)]
        check_in_browser(index, expected, first, args.screenshot, check)
    size = sum(f.stat().st_size for f in args.report.rglob("*") if f.is_file())
    print(f"page folder {args.report}: {size / 1e6:.1f} MB, index.html {index.stat().st_size / 1e3:.0f} kB")
    if failures:
        sys.exit(f"check_report: {len(failures)} check(s) failed on {index}")


if __name__ == "__main__":
    try:
        main()
    except (OSError, RuntimeError) as e:
        sys.exit(f"check_report: {e}")
