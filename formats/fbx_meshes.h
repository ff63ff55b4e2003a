#pragma once
// hull-gen's FBX input, read through assimp: the bones of a game or web asset. See
// formats/meshes.md, "FBX".

#include <optional>
#include <string>
#include <vector>

#include "lib/geometry/bone_hull.h"

namespace sinew {

// The bone meshes of the FBX file `path`, points in metres (the file's numbers times
// `metres_per_unit`, or the unit the file declares, else centimetres): one per node with a mesh,
// named after the node, its vertices moved by the node's world transform; a skinned mesh gives
// one per bone instead, named after the bone, of the vertices whose largest weight is that
// bone's (bones with fewer than four give none). An unreadable file, one without meshes, or a
// build without assimp is a sinew::Error naming the file.
std::vector<BoneMesh> read_fbx_meshes(const std::string& path,
                                      std::optional<double> metres_per_unit);

}  // namespace sinew
