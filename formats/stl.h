#pragma once
// STL (stereolithography) meshes, as far as hull-gen needs them: the triangles' corners.
// See formats/meshes.md.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// The corners of every triangle of an ASCII or binary STL file, in the file's unit (a corner
// shared by several triangles appears once per triangle); `file_name` is used in messages.
// A file is binary when its size is 84 + 50·n bytes for the n triangles its header declares,
// else ASCII ("solid ..."). Malformed input is a sinew::Error (with a line for ASCII files).
std::vector<Eigen::Vector3d> parse_stl_points(const std::string& file_name, std::string_view bytes);

}  // namespace sinew
