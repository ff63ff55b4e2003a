#pragma once
// Wavefront OBJ meshes, as far as hull-gen needs them: the vertex positions. See
// formats/meshes.md.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// The positions of every `v` line of OBJ text, in the file's unit; `file_name` is used in
// messages. Faces (`f`, `l`, `p`) are checked to name existing vertices; other lines are
// ignored. Malformed input is a sinew::Error with file and line.
std::vector<Eigen::Vector3d> parse_obj_points(const std::string& file_name, std::string_view text);

}  // namespace sinew
