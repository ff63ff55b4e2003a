#pragma once
// hull-gen as one call: bone meshes in, one convex hull per bone with its mass properties out.

#include <optional>
#include <string>
#include <vector>

#include "formats/text_file.h"
#include "lib/geometry/bone_hull.h"

namespace sinew {

struct HullRequest {
  std::vector<std::string> inputs;  // mesh files (formats/meshes.md); "-": a .bdy on standard input
  std::optional<std::string> input_unit;  // m, cm, mm; empty: each format's own
  HullOptions options;                    // density, vertex budget
  std::string output;                     // the hulls file
};

// The hulls file, built in memory; errors are sinew::Errors naming the file.
std::vector<OutputFile> make_hulls(const HullRequest& request);

}  // namespace sinew
