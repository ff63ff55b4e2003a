#!/usr/bin/env python3
"""Every relative link in README.md and docs/ resolves (ctest doc-links).

    doc_links.py ROOT

A link [text](path) or [text](path#anchor) must name a file or folder that exists, relative to
the page; an anchor into a Markdown page must be one of its headings, as GitHub makes them
(lower case, punctuation dropped, spaces to '-'). Web links (http:, https:, mailto:) are not
followed.
"""

import os
import re
import sys

LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^\s*```")


def pages(root):
    yield os.path.join(root, "README.md")
    for folder, _, files in os.walk(os.path.join(root, "docs")):
        for name in sorted(files):
            if name.endswith(".md"):
                yield os.path.join(folder, name)


def anchors(path):
    found = set()
    inside = False
    for line in open(path, encoding="utf-8"):
        if FENCE.match(line):
            inside = not inside
            continue
        match = re.match(r"#+\s+(.*?)\s*#*\s*$", line)
        if match and not inside:
            text = re.sub(r"[`*_]", "", match.group(1)).lower()
            found.add(re.sub(r"\s", "-", re.sub(r"[^\w\s-]", "", text)))
    return found


def links(path):
    inside = False
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        if FENCE.match(line):
            inside = not inside
            continue
        if not inside:
            for match in LINK.finditer(line):
                yield number, match.group(1)


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    broken = []
    checked = 0
    for page in pages(root):
        for number, target in links(page):
            if re.match(r"[a-z]+:", target):
                continue
            checked += 1
            path, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
            where = f"{os.path.relpath(page, root)}:{number}"
            if not os.path.exists(resolved):
                broken.append(f"{where}: {target}: no such file")
            elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                broken.append(f"{where}: {target}: no heading #{anchor}")
    for line in broken:
        print(line, file=sys.stderr)
    print(f"doc-links: {checked} relative links, {len(broken)} broken")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
