#pragma once
// PLY (Stanford polygon file) meshes, as far as hull-gen needs them: the vertex positions.
// See formats/meshes.md.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// The x, y, z of every instance of the `vertex` element of a PLY file (ascii,
// binary_little_endian or binary_big_endian), in the file's unit; `file_name` is used in
// messages. Every element the header declares is read, so that a count that disagrees with
// the data, a truncated file or a value that is not a finite number is an Error (with a line
// for ASCII data, a byte offset for binary data). A header line that is no PLY keyword is
// skipped, with a warning ("file:line: warning: ...") in `warnings` where given.
std::vector<Eigen::Vector3d> parse_ply_points(const std::string& file_name, std::string_view bytes,
                                              std::vector<std::string>* warnings = nullptr);

}  // namespace sinew
