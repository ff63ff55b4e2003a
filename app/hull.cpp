#include "app/hull.h"

#include "formats/bone_meshes.h"
#include "formats/hulls_file.h"
#include "formats/length_unit.h"

namespace sinew {

std::vector<OutputFile> make_hulls(const HullRequest& request) {
  std::optional<double> metres;
  if (request.input_unit) metres = metres_per_unit(*request.input_unit);
  std::vector<BoneMesh> meshes;
  for (const std::string& input : request.inputs) {
    for (BoneMesh& mesh : read_bone_meshes(input, metres)) meshes.push_back(std::move(mesh));
  }
  return {{request.output, format_hulls(make_bone_hulls(meshes, request.options))}};
}

}  // namespace sinew
