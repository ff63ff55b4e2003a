#pragma once
// glTF 2.0 scenes (.gltf JSON with embedded or external buffers, .glb binary), as far as
// hull-gen needs them: the positions of each node's mesh in world space. See
// formats/meshes.md.

#include <string>
#include <string_view>
#include <vector>

#include "lib/geometry/bone_hull.h"

namespace sinew {

// One BoneMesh per node that has a mesh, in node order: named after the node ("node<i>" when
// it has none), holding the POSITION data of all its primitives moved by the node's world
// transform (its own and its ancestors' matrix or translation·rotation·scale), in the file's
// unit (metres, by the glTF specification). A skinned mesh gives one BoneMesh per joint of
// its skin instead, named after the joint's node, of the vertices whose largest weight is
// that joint's, at their bind-pose positions (the specification ignores a skinned node's
// transform); joints with fewer than four such vertices give none. `bytes` is the file's content,
// `binary` says whether it is a .glb, `base_dir` is where external buffers are looked up.
// Malformed input, data the reader does not support (quantized or compressed positions) or
// an accessor that reaches past its buffer is a sinew::Error naming the file.
std::vector<BoneMesh> parse_gltf_meshes(const std::string& file_name, std::string_view bytes,
                                        bool binary, const std::string& base_dir);

}  // namespace sinew
