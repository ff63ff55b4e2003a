#!/usr/bin/env python3
"""Fails when the folders of lib/ include each other round in a circle.

    folder_cycles.py [ROOT]

Each folder of lib/ is a layer: a file in lib/A that includes "lib/B/..." makes A depend on
B. The layers must form a tree of dependencies with no way back (core at the bottom, training
at the top), so that each folder can be read, tested and replaced knowing only those below it.
Prints every cycle with the includes that make it; exits 1 if there is one.
"""

import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s+"lib/([A-Za-z0-9_]+)/[^"]+"')


def folder_includes(lib):
    """{folder: {folder it includes: [the including files]}} over lib/'s .h and .cpp files."""
    edges = {}
    for path in sorted(lib.rglob("*")):
        if path.suffix not in (".h", ".cpp") or not path.is_file():
            continue
        folder = path.relative_to(lib).parts[0]
        for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
            match = INCLUDE.match(line)
            if match and match.group(1) != folder:
                edges.setdefault(folder, {}).setdefault(match.group(1), []).append(str(path))
    return edges


def cycles(edges):
    """The strongly connected components of more than one folder (Tarjan's algorithm)."""
    index, low, on_stack, stack, found = {}, {}, set(), [], []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in sorted(edges.get(node, {})):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(edges):
        if node not in index:
            visit(node)
    return found


def main():
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    edges = folder_includes(root / "lib")
    found = cycles(edges)
    for component in found:
        print(f"folder_cycles: lib/ folders include each other round: {', '.join(component)}")
        for source in component:
            for target in component:
                for path in edges.get(source, {}).get(target, []):
                    print(f"  {source} -> {target}: {path}")
    if found:
        return 1
    layers = sorted(edges, key=lambda f: len(edges[f]))
    print(f"folder_cycles: {len(edges)} lib/ folders, no cycles ({', '.join(layers)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
