#include "lib/geometry/bone_hull.h"

#include <map>

#include "lib/geometry/mass_properties.h"
#include "lib/geometry/vertex_budget_hull.h"

namespace sinew {
namespace {

// "file:line", "file" or "" (no file), as messages name a place.
std::string place(const SourceLocation& where) {
  return where.line > 0 ? where.file + ":" + std::to_string(where.line) : where.file;
}

}  // namespace

BoneHull make_bone_hull(const BoneMesh& mesh, const HullOptions& options) {
  BoneHull bone;
  bone.name = mesh.name;
  bone.density = options.density;
  bone.source = mesh.source;
  try {
    ConvexHull exact = convex_hull(mesh.points);
    bone.mass = mass_properties(exact, options.density);
    bone.hull = options.max_vertices > 0 ? hull_with_vertex_budget(exact, options.max_vertices) : std::move(exact);
  } catch (const Error& e) {
    throw Error(mesh.source, "'" + mesh.name + "': " + e.what());
  }
  return bone;
}

std::vector<BoneHull> make_bone_hulls(const std::vector<BoneMesh>& meshes, const HullOptions& options) {
  std::map<std::string, const BoneMesh*> by_name;
  std::vector<BoneHull> hulls;
  for (const BoneMesh& mesh : meshes) {
    auto [first, inserted] = by_name.emplace(mesh.name, &mesh);
    if (!inserted) {
      throw Error(mesh.source, "a second bone named '" + mesh.name + "' (the first is at " +
                                   place(first->second->source) + ")");
    }
    hulls.push_back(make_bone_hull(mesh, options));
  }
  return hulls;
}

}  // namespace sinew
