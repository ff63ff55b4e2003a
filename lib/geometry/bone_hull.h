#pragma once
// One bone's collision body as hull-gen makes it and rig-import reads it.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/core/error.h"
#include "lib/geometry/convex_hull.h"

namespace sinew {

// One bone's surface mesh as hull-gen needs it: its points (the faces do not matter to a
// convex hull).
struct BoneMesh {
  std::string name;  // .bdy NAME, glTF node name, mesh file stem
  std::vector<Eigen::Vector3d>
      points;             // #P positions, metres, in the frame of the file (world space)
  SourceLocation source;  // where it was read from, for messages
};

// All in SI units, in the frame of the mesh it came from (world space for Maya exports).
struct BoneHull {
  std::string name;       // the bone's name
  ConvexHull hull;        // metres; the collision shape
  double density = 0;     // kg/m³
  MassProperties mass;    // of the exact convex hull's solid at `density`
  SourceLocation source;  // where it was read from, for messages
};

struct HullOptions {
  double density = 1900;  // kg/m³: cortical bone is about 1.9 g/cm³
  int max_vertices = 0;   // > 0: the hull written has at most this many vertices (≥ 4)
};

// The bone hull of a mesh: its convex hull, cut down to options.max_vertices when that is
// set (hull_with_vertex_budget: the smaller hull still encloses every point), and the mass
// properties of the exact convex hull at options.density. The vertex budget is a limit of
// collision shapes and does not change the bone's mass. Points that span no volume are an
// Error at mesh.source that names the bone.
BoneHull make_bone_hull(const BoneMesh& mesh, const HullOptions& options);

// make_bone_hull for each mesh, in order; two meshes of the same name are an Error at the
// second.
std::vector<BoneHull> make_bone_hulls(const std::vector<BoneMesh>& meshes,
                                      const HullOptions& options);

}  // namespace sinew
