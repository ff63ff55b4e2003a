#include "app/hull.h"

#include <cctype>
#include <set>

#include "formats/bone_meshes.h"
#include "formats/hulls_file.h"
#include "formats/length_unit.h"
#include "lib/core/error.h"

namespace sinew {

std::vector<OutputFile> make_hulls(const HullRequest& request, std::vector<std::string>* warnings) {
  std::optional<double> metres;
  if (request.input_unit) metres = metres_per_unit(*request.input_unit);
  std::vector<BoneMesh> meshes;
  for (const std::string& input : request.inputs) {
    for (BoneMesh& mesh : read_bone_meshes(input, metres, warnings))
      meshes.push_back(std::move(mesh));
  }
  const std::vector<BoneHull> hulls = make_bone_hulls(meshes, request.options);
  std::vector<OutputFile> files{{request.output, format_hulls(hulls)}};
  if (request.mesh_out.empty()) return files;
  std::set<std::string> names;
  for (const BoneHull& hull : hulls) {
    std::string name = hull.name;
    for (char& c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
    }
    const std::string path =
        request.mesh_out + "/" + name + "." + mesh_file_extension(request.mesh_format);
    if (!names.insert(path).second)
      throw Error({request.mesh_out, 0}, "two bones would be written as " + path + ": rename one");
    files.push_back({path, format_hull_mesh(hull.hull, request.mesh_format, hull.name)});
  }
  return files;
}

}  // namespace sinew
