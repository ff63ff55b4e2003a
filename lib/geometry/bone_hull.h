#pragma once
// One bone's collision body as hull-gen makes it and rig-import reads it.

#include <string>

#include "lib/core/error.h"
#include "lib/geometry/convex_hull.h"

namespace sinew {

// All in SI units, in the frame of the mesh it came from (world space for Maya exports).
struct BoneHull {
  std::string name;        // the bone's name (.bdy NAME, glTF node name, mesh file stem)
  ConvexHull hull;         // metres
  double density = 0;      // kg/m³
  MassProperties mass;     // of the hull's solid at `density`
  SourceLocation source;   // where it was read from, for messages
};

}  // namespace sinew

namespace sinew {

// The bone hull of a mesh's points (metres): convex hull and mass properties at `density`
// (kg/m³). Points that span no volume are an Error at `source`, naming the bone.
BoneHull make_bone_hull(const std::string& name, const std::vector<Eigen::Vector3d>& points, double density,
                        const SourceLocation& source);

}  // namespace sinew
