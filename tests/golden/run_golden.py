#!/usr/bin/env python3
"""Golden-file test runner for sinew's executables.

A case is a folder holding:
  cmd         the command line, run by /bin/sh in a scratch copy of the case folder,
              with build/bin first on PATH and $ROOT (the repository) and $SAMPLES
              (its samples/ folder) set
  tolerance   optional: `rel=R abs=A` for numbers in the outputs (default rel=1e-9 abs=1e-12)
  ...         any input files the command reads
  expected/   what the run must give:
    status      the exit status
    stdout      standard output
    stderr      standard error
    files/      every file the command leaves in the scratch folder, and no others

Text is compared exactly, except numbers, which match within the tolerance:
|a - b| <= abs + rel * max(|a|, |b|).  A failing command must leave no output file:
its expected/files/ is empty.

A case reads only its own folder, $SAMPLES, and tests/data: never another case's folder or
expected/ (a cmd naming tests/golden/ fails, and --update refuses it), so that every case
can be run and refreshed alone and in any order.  Inputs that one tool's cases take from
another tool (the sample rig, a short clip, a trained network) are the shared fixtures in
tests/data/fixtures/, read as $ROOT/tests/data/fixtures/NAME (where the file's path would
reach an output, the cmd copies it into the scratch folder and removes it at the end, as
rig-import/mjcf-two-end-effectors does with tests/data's finger.xml: an output naming the
checkout's path fails the case, as it would differ in another clone).  `make fixtures`
(tests/data/fixtures/make_fixtures.sh BIN) remakes them with the tools; its header says how
each is made and which are kept by hand.  They change only when someone runs it on
purpose: review `git diff tests/data/fixtures`, then `make goldens` refreshes the cases
that read them.

  run_golden.py --bin build/bin --root . CASE...          run cases (folders, searched for cmd)
  run_golden.py --bin build/bin --root . --update DIR...  rewrite expected/ from real runs
  --order reverse, --order shuffle [--seed N]             run or rewrite them in another order
"""

import argparse
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

OTHER_CASES = re.compile(r"tests/golden\b")
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf)\b")
TIMEOUT_SECONDS = 300


def find_cases(paths):
    cases = []
    for path in paths:
        for folder, dirs, files in os.walk(path):
            dirs[:] = sorted(d for d in dirs if d != "expected")
            if "cmd" in files:
                cases.append(folder)
                dirs[:] = []
    return sorted(cases)


def foreign_read(case):
    """Says why the case's cmd reads another case's folder, or None when it does not."""
    if OTHER_CASES.search(open(os.path.join(case, "cmd")).read()):
        return ("cmd names tests/golden/: a case reads its own folder, $SAMPLES and tests/data "
                "(shared inputs in tests/data/fixtures/), never another case's folder")
    return None


def read_tolerance(case):
    rel, tol_abs = 1e-9, 1e-12
    path = os.path.join(case, "tolerance")
    if os.path.exists(path):
        for field in open(path).read().split():
            key, _, value = field.partition("=")
            if key == "rel":
                rel = float(value)
            elif key == "abs":
                tol_abs = float(value)
            else:
                raise SystemExit(f"{path}: unknown field {field!r}")
    return rel, tol_abs


def run_case(case, bin_dir, root):
    """Runs the case in a scratch folder; returns (status, stdout, stderr, {name: bytes})."""
    with tempfile.TemporaryDirectory(prefix="sinew-golden-") as scratch:
        inputs = set()
        for name in os.listdir(case):
            if name in ("expected", "cmd", "tolerance"):
                continue
            source = os.path.join(case, name)
            target = os.path.join(scratch, name)
            if os.path.isdir(source):
                shutil.copytree(source, target)
            else:
                shutil.copy2(source, target)
        for folder, _, files in os.walk(scratch):
            for name in files:
                inputs.add(os.path.relpath(os.path.join(folder, name), scratch))
        env = dict(os.environ)
        env["PATH"] = os.path.abspath(bin_dir) + os.pathsep + env.get("PATH", "")
        env["ROOT"] = os.path.abspath(root)
        env["SAMPLES"] = os.path.join(os.path.abspath(root), "samples")
        env["LC_ALL"] = "C"
        command = open(os.path.join(case, "cmd")).read().strip()
        result = subprocess.run(["/bin/sh", "-c", command], cwd=scratch, env=env,
                                capture_output=True, timeout=TIMEOUT_SECONDS, stdin=subprocess.DEVNULL)
        outputs = {}
        for folder, _, files in os.walk(scratch):
            for name in files:
                path = os.path.join(folder, name)
                relative = os.path.relpath(path, scratch)
                if relative not in inputs:
                    outputs[relative] = open(path, "rb").read()
        return result.returncode, result.stdout, result.stderr, outputs


def checkout_paths(root, stdout, stderr, outputs):
    """The outputs that name the checkout's own path: they would differ in another clone."""
    path = os.path.abspath(root).encode()
    streams = {"stdout": stdout, "stderr": stderr, **outputs}
    return [f"{name} names the checkout's path {path.decode()}: copy the input into the scratch "
            f"folder (run_golden.py's header)" for name, text in streams.items() if path in text]


def numbers_match(a, b, rel, tol_abs):
    x, y = float(a), float(b)
    if math.isnan(x) or math.isnan(y) or math.isinf(x) or math.isinf(y):
        return a == b
    return abs(x - y) <= tol_abs + rel * max(abs(x), abs(y))


def compare_text(expected, actual, rel, tol_abs):
    """Returns None when equal, else a description of the first difference."""
    if expected == actual:
        return None
    try:
        expected_text, actual_text = expected.decode(), actual.decode()
    except UnicodeDecodeError:
        return "binary contents differ"
    expected_lines = expected_text.split("\n")
    actual_lines = actual_text.split("\n")
    for number, (want, got) in enumerate(zip(expected_lines, actual_lines), start=1):
        if want == got:
            continue
        want_parts, got_parts = NUMBER.split(want), NUMBER.split(got)
        want_numbers, got_numbers = NUMBER.findall(want), NUMBER.findall(got)
        same = (want_parts == got_parts and len(want_numbers) == len(got_numbers) and
                all(numbers_match(a, b, rel, tol_abs) for a, b in zip(want_numbers, got_numbers)))
        if not same:
            return f"line {number}:\n    expected: {want}\n    actual:   {got}"
    if len(expected_lines) != len(actual_lines):
        return f"expected {len(expected_lines)} lines, got {len(actual_lines)}"
    return None


def check_case(case, bin_dir, root):
    problem = foreign_read(case)
    if problem:
        return [problem]
    status, stdout, stderr, outputs = run_case(case, bin_dir, root)
    expected_dir = os.path.join(case, "expected")
    rel, tol_abs = read_tolerance(case)
    failures = checkout_paths(root, stdout, stderr, outputs)
    want_status = int(open(os.path.join(expected_dir, "status")).read().strip())
    if status != want_status:
        failures.append(f"exit status: expected {want_status}, got {status}")
    for stream, actual in (("stdout", stdout), ("stderr", stderr)):
        want = open(os.path.join(expected_dir, stream), "rb").read()
        difference = compare_text(want, actual, rel, tol_abs)
        if difference:
            failures.append(f"{stream}: {difference}")
    files_dir = os.path.join(expected_dir, "files")
    expected_files = set()
    if os.path.isdir(files_dir):
        for folder, _, files in os.walk(files_dir):
            for name in files:
                if name != ".keep":
                    expected_files.add(os.path.relpath(os.path.join(folder, name), files_dir))
    for name in sorted(expected_files - outputs.keys()):
        failures.append(f"{name}: not written")
    for name in sorted(outputs.keys() - expected_files):
        failures.append(f"{name}: written, but not expected")
    for name in sorted(expected_files & outputs.keys()):
        want = open(os.path.join(files_dir, name), "rb").read()
        difference = compare_text(want, outputs[name], rel, tol_abs)
        if difference:
            failures.append(f"{name}: {difference}")
    return failures


def update_case(case, bin_dir, root):
    """Rewrites expected/; returns the exit status, or the problems that leave it as it was."""
    status, stdout, stderr, outputs = run_case(case, bin_dir, root)
    problems = checkout_paths(root, stdout, stderr, outputs)
    if problems:
        return problems
    expected_dir = os.path.join(case, "expected")
    shutil.rmtree(expected_dir, ignore_errors=True)
    os.makedirs(os.path.join(expected_dir, "files"))
    open(os.path.join(expected_dir, "status"), "w").write(f"{status}\n")
    open(os.path.join(expected_dir, "stdout"), "wb").write(stdout)
    open(os.path.join(expected_dir, "stderr"), "wb").write(stderr)
    for name, contents in outputs.items():
        path = os.path.join(expected_dir, "files", name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        open(path, "wb").write(contents)
    # git keeps no empty folders: mark an empty files/ so that "no output" is recorded.
    if not outputs:
        open(os.path.join(expected_dir, "files", ".keep"), "w").close()
    return status


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bin", required=True, help="folder of the executables (build/bin)")
    parser.add_argument("--root", required=True, help="the repository")
    parser.add_argument("--update", action="store_true", help="rewrite expected/ from real runs")
    parser.add_argument("--order", choices=("sorted", "reverse", "shuffle"), default="sorted",
                        help="the order the cases run in (default sorted)")
    parser.add_argument("--seed", type=int, help="--order shuffle: the shuffle's seed (default: a random one, printed)")
    parser.add_argument("paths", nargs="+", help="case folders, or folders to search for cases")
    args = parser.parse_args()
    cases = find_cases(args.paths)
    if not cases:
        raise SystemExit("run_golden.py: no cases found")
    if args.order == "reverse":
        cases.reverse()
    elif args.order == "shuffle":
        seed = args.seed if args.seed is not None else random.randrange(2**32)
        print(f"order: shuffled with --seed {seed}")
        random.Random(seed).shuffle(cases)
    failed = 0
    for case in cases:
        if args.update:
            problem = foreign_read(case)
            if problem:
                failed += 1
                print(f"NOT UPDATED {case}: {problem}")
                continue
            status = update_case(case, args.bin, args.root)
            if isinstance(status, list):
                failed += 1
                print(f"NOT UPDATED {case}: {'; '.join(status)}")
                continue
            print(f"updated {case} (exit status {status})")
            continue
        failures = check_case(case, args.bin, args.root)
        if failures:
            failed += 1
            print(f"FAIL {case}")
            for failure in failures:
                print("  " + failure.replace("\n", "\n  "))
        else:
            print(f"ok   {case}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
