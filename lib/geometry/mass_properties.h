#pragma once
// Mass properties of a closed triangle mesh by the divergence theorem (§4.2.4, appendix B).

#include "lib/geometry/convex_hull.h"

namespace sinew {

// Volume, mass, centre of mass and inertia tensor (about the centre of mass, in the mesh's
// axes) of the solid bounded by `hull`, of uniform `density` (kg/m³). The surface must be
// closed and wound outward; the result is exact for the polyhedron, up to rounding.
MassProperties mass_properties(const ConvexHull& hull, double density);

}  // namespace sinew
