#include "lib/geometry/bone_hull.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "lib/geometry/mass_properties.h"
#include "lib/geometry/vertex_budget_hull.h"

namespace sinew {
namespace {

// "file:line", "file" or "" (no file), as messages name a place.
std::string place(const SourceLocation& where) {
  return where.line > 0 ? where.file + ":" + std::to_string(where.line) : where.file;
}

// A number for a message, to three digits.
std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Points that are flat or straight in the file can come out of a unit conversion a few
// roundings off their plane or line, and make a sliver of no use as a rigid body: reject a
// hull whose volume is under 1e-12 of the cube of its size (a real bone is above 1e-4).
void require_thickness(const ConvexHull& hull, double volume) {
  Eigen::Vector3d lowest = hull.vertices.front(), highest = hull.vertices.front();
  for (const Eigen::Vector3d& v : hull.vertices) {
    lowest = lowest.cwiseMin(v);
    highest = highest.cwiseMax(v);
  }
  double size = (highest - lowest).norm();
  if (volume <= 1e-12 * size * size * size) {
    throw Error("the points span almost no volume for their extent: their hull of " +
                format_number(volume) + " m³ is under 1e-12 of the cube of its size, " +
                format_number(size) +
                " m (flat or on a line to within rounding, or a point far "
                "off the rest)");
  }
}

}  // namespace

BoneHull make_bone_hull(const BoneMesh& mesh, const HullOptions& options) {
  if (!(options.density > 0 && std::isfinite(options.density))) {
    throw Error("the density must be a positive finite number, not " +
                format_number(options.density));
  }
  BoneHull bone;
  bone.name = mesh.name;
  bone.density = options.density;
  bone.source = mesh.source;
  try {
    ConvexHull exact = convex_hull(mesh.points);
    bone.mass = mass_properties(exact, options.density);
    const MassProperties& mass = bone.mass;
    if (!std::isfinite(mass.volume) || !std::isfinite(mass.mass) ||
        !mass.center_of_mass.allFinite() || !mass.inertia.allFinite()) {
      throw Error("its mass properties overflow a double (mass " + format_number(mass.mass) +
                  "): are the coordinates in the length unit they say?");
    }
    require_thickness(exact, bone.mass.volume);
    bone.hull = options.max_vertices > 0 ? hull_with_vertex_budget(exact, options.max_vertices)
                                         : std::move(exact);
  } catch (const Error& e) {
    throw Error(mesh.source, "'" + mesh.name + "': " + e.what());
  }
  return bone;
}

std::vector<BoneHull> make_bone_hulls(const std::vector<BoneMesh>& meshes,
                                      const HullOptions& options) {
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
