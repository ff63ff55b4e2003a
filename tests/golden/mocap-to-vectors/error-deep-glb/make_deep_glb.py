"""A GLB whose JSON nests 30,000 arrays deep (tinygltf's recursive parser overflows its stack)."""
import struct
import sys

json = ('{"asset":{"version":"2.0"},"extras":' + '[' * 30000 + ']' * 30000 + '}').encode()
json += b' ' * (-len(json) % 4)
header = struct.pack('<III', 0x46546C67, 2, 12 + 8 + len(json))
with open(sys.argv[1], 'wb') as out:
    out.write(header + struct.pack('<II', len(json), 0x4E4F534A) + json)
