#pragma once
// Object File Format (OFF) meshes, as far as hull-gen needs them: the vertex positions. See
// formats/meshes.md.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// The vertex positions of ASCII OFF text (OFF, and the COFF/NOFF/STOFF variants that add
// colours, normals or texture coordinates to each vertex), in the file's unit; `file_name` is
// used in messages. The header's counts must match the vertex and face lines that follow,
// and faces must name existing vertices. Malformed input is a sinew::Error with file and line.
std::vector<Eigen::Vector3d> parse_off_points(const std::string& file_name, std::string_view text);

}  // namespace sinew
