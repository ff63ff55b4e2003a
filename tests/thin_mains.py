#!/usr/bin/env python3
"""Fails when a tool's main.cpp is no longer thin enough to take in at a glance.

    thin_mains.py [ROOT]

Every tools/<tool>/main.cpp stays within MAX_LINES lines and its Run() within MAX_RUN_LINES:
the options and the request they make live in tools/common/<tool>_command.h, the work in
app/, so that a main is the tool's outline (parse, call, write) and a fuzzer or a test parses
a tool's command line without including its main.
"""

import re
import sys
from pathlib import Path

MAX_LINES = 120
MAX_RUN_LINES = 25


def run_lines(lines):
    """The lines of the function `int Run(...)` from its signature to its closing brace."""
    for start, line in enumerate(lines):
        if re.match(r"int Run\(", line):
            for end in range(start, len(lines)):
                if lines[end] == "}":
                    return end - start + 1
    return None


def main():
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    mains = sorted((root / "tools").glob("*/main.cpp"))
    failures = []
    for path in mains:
        lines = path.read_text(encoding="utf-8").splitlines()
        run = run_lines(lines)
        where = path.relative_to(root)
        if len(lines) > MAX_LINES:
            failures.append(f"{where}: {len(lines)} lines (at most {MAX_LINES})")
        if run is None:
            failures.append(f"{where}: no 'int Run(' at the start of a line")
        elif run > MAX_RUN_LINES:
            failures.append(f"{where}: its Run is {run} lines (at most {MAX_RUN_LINES})")
        print(f"thin_mains: {where}: {len(lines)} lines, Run {run}")
    for failure in failures:
        print(f"thin_mains: {failure}")
    if not mains:
        print("thin_mains: no tools/*/main.cpp found")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
