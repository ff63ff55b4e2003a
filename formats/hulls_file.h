#pragma once
// The hulls file (.hulls): hull-gen's output, rig-import's input. See formats/hulls.md.

#include <string>
#include <vector>

#include "lib/geometry/bone_hull.h"

namespace sinew {

// Parses a hulls file; `file_name` is used in messages. Malformed input is a sinew::Error
// with file and line.
std::vector<BoneHull> parse_hulls(const std::string& file_name, const std::string& text);
std::vector<BoneHull> read_hulls_file(const std::string& path);

// The text of a hulls file holding `hulls` (in metres, kg/m³, kg, kg·m²).
std::string format_hulls(const std::vector<BoneHull>& hulls);

}  // namespace sinew
