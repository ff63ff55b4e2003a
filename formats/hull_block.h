#pragma once
// The part of a tagged file that holds a convex hull and its inertia, shared by the hulls
// file (formats/hulls.md) and the rig file (formats/rig.md):
//   <inertia> three rows of three numbers </inertia>
//   <vertices=n> n rows "x y z" </vertices>
//   <triangles=t> t rows "i j k" (0-based vertex indices) </triangles>

#include <Eigen/Core>

#include "formats/tagged_text.h"
#include "lib/geometry/convex_hull.h"

namespace sinew {

// Reads the three blocks at the reader's current line. Lengths are multiplied by
// `metres_per_unit` (the inertia, kg·unit², by its square). A triangle index that is no
// vertex's is an Error at its block's line.
void read_inertia_and_hull(TaggedReader& reader, double metres_per_unit, Eigen::Matrix3d& inertia,
                           ConvexHull& hull);

void write_inertia_and_hull(TaggedWriter& out, const Eigen::Matrix3d& inertia,
                            const ConvexHull& hull);

// The <inertia> block alone (the rig file's object), and the <vertices> and <triangles> blocks
// alone (a contact mesh of the rig file).
void read_inertia(TaggedReader& reader, double metres_per_unit, Eigen::Matrix3d& inertia);
void write_inertia(TaggedWriter& out, const Eigen::Matrix3d& inertia);
void read_hull(TaggedReader& reader, double metres_per_unit, ConvexHull& hull);
void write_hull(TaggedWriter& out, const ConvexHull& hull);

}  // namespace sinew
