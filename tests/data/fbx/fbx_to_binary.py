#!/usr/bin/env python3
"""Writes an ASCII FBX as binary FBX 7.4 (plain Python 3), for the golden tests' binary cases.

  python3 tests/data/fbx/fbx_to_binary.py IN.fbx OUT.fbx     the same file, binary
  python3 tests/data/fbx/fbx_to_binary.py --deep N OUT.fbx   N records, each nested in the one before

The ASCII input is of the kind make_fbx_fixtures.py and tests/data/meshes/make_fixtures.py
write: elements `Key: value, ... { ... }`, quoted strings, numbers, arrays `*N { a: ... }`.
Binary FBX types each value, and assimp reads each as a given type, so the types follow
assimp's readers: an object's id (the first value of an element in Objects) and the ids of a
connection are int64 ('L'); a property's values (P) are by the property's type: int32 ('I') for
int, enum, bool and Integer, int64 for KTime, double ('D') otherwise; arrays of KeyTime are
int64 ('l'), of Indexes, PolygonVertexIndex and KeyAttrFlags int32 ('i'), all others double
('d'); any other number is int32 where it is an integer, else double.
"""

import re
import struct
import sys

INT32_PROPERTY_TYPES = {"int", "enum", "bool", "Integer", "Bool"}
INT64_ARRAYS = {"KeyTime"}
INT32_ARRAYS = {"Indexes", "PolygonVertexIndex", "KeyAttrFlags", "KeyAttrRefCount"}
TOKEN = re.compile(r'\s*(?:;[^\n]*|"([^"]*)"|([A-Za-z_][A-Za-z0-9_|]*):|(\*\d+)|([{},])|([^\s{},;"]+))')


def tokens(text):
    """(kind, value): ("string", s), ("key", k), ("count", n), ("mark", c), ("word", w)."""
    for match in TOKEN.finditer(text):
        string, key, count, mark, word = match.groups()
        if string is not None:
            yield "string", string
        elif key is not None:
            yield "key", key
        elif count is not None:
            yield "count", int(count[1:])
        elif mark is not None:
            yield "mark", mark
        elif word is not None:
            yield "word", word


def parse(stream, scope):
    """The elements up to the closing brace (or the end): [(key, values, children)]."""
    elements = []
    for kind, value in stream:
        if kind == "mark" and value == "}":
            return elements
        if kind != "key":
            continue
        key, values, children = value, [], None
        for kind, value in stream:
            if kind == "mark" and value == ",":
                continue
            if kind == "mark" and value == "{":
                children = parse(stream, key)
                break
            if kind == "mark" and value == "}":  # the scope ends with this element
                elements.append((key, values, None))
                return elements
            if kind == "key":  # the next element: this one had no braces
                elements.append((key, values, None))
                key, values = value, []
                continue
            values.append((kind, value))
        else:
            elements.append((key, values, None))
            return elements
        if values and values[-1][0] == "count":  # an array: its values are a: ... inside
            array = [v for _, v in children[0][1]] if children else []
            values = values[:-1] + [("array", array)]
            children = None
        elements.append((key, values, children))
    return elements


def number(word, code):
    if code in "IL":
        return code.encode() + struct.pack("<i" if code == "I" else "<q", int(word))
    return b"D" + struct.pack("<d", float(word))


def value_bytes(key, values, scope):
    out = b""
    property_type = values[1][1] if key == "P" and len(values) > 1 else None
    for index, (kind, value) in enumerate(values):
        if kind == "string":
            data = value.encode()
            out += b"S" + struct.pack("<I", len(data)) + data
        elif kind == "array":
            code, fmt = ("l", "<q") if key in INT64_ARRAYS else ("i", "<i") if key in INT32_ARRAYS else ("d", "<d")
            data = b"".join(struct.pack(fmt, int(v) if code != "d" else float(v)) for v in value)
            out += code.encode() + struct.pack("<III", len(value), 0, len(data)) + data
        elif key == "C" or (scope == "Objects" and index == 0):
            out += number(value, "L")
        elif key == "P":
            out += number(value, "I" if property_type in INT32_PROPERTY_TYPES else
                          "L" if property_type == "KTime" else "D")
        else:
            out += number(value, "I" if re.fullmatch(r"-?\d+", value) else "D")
    return out


def records(elements, scope, offset):
    """The binary records of `elements` starting at file offset `offset`."""
    out = b""
    for key, values, children in elements:
        properties = value_bytes(key, values, scope)
        start = offset + len(out)
        body = properties
        header_size = 13 + len(key)
        if children is not None:
            body += records(children, key, start + header_size + len(properties)) + b"\0" * 13
        out += struct.pack("<IIIB", start + header_size + len(body), len(values), len(properties),
                           len(key)) + key.encode() + body
    return out


HEADER = b"Kaydara FBX Binary  \0\x1a\0" + struct.pack("<I", 7400)


def deep(count):
    """`count` records "A", each holding the next (the innermost is empty)."""
    opening = []
    offset = len(HEADER)
    for level in range(count):
        inner = count - level - 1  # records inside this one
        end = offset + 14 + inner * (14 + 13)
        opening.append(struct.pack("<IIIB", end, 0, 0, 1) + b"A")
        offset += 14
    closing = b"\0" * 13 * (count - 1)
    return HEADER + b"".join(opening) + closing + b"\0" * 13


def main():
    if sys.argv[1] == "--deep":
        data = deep(int(sys.argv[2]))
    else:
        with open(sys.argv[1]) as f:
            data = HEADER + records(parse(tokens(f.read()), None), None, len(HEADER)) + b"\0" * 13
    with open(sys.argv[-1], "wb") as out:
        out.write(data)


if __name__ == "__main__":
    main()
