#include "lib/geometry/bone_hull.h"

#include "lib/geometry/mass_properties.h"

namespace sinew {

BoneHull make_bone_hull(const std::string& name, const std::vector<Eigen::Vector3d>& points, double density,
                        const SourceLocation& source) {
  BoneHull bone;
  bone.name = name;
  bone.density = density;
  bone.source = source;
  try {
    bone.hull = convex_hull(points);
  } catch (const Error& e) {
    throw Error(source, "'" + name + "': " + e.what());
  }
  bone.mass = mass_properties(bone.hull, density);
  return bone;
}

}  // namespace sinew
