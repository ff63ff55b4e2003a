#pragma once
// A convex hull cut down to a vertex budget that still encloses every point of the original
// (physics engines limit hull size: PhysX takes at most 255 vertices, §4.2.4).

#include "lib/geometry/convex_hull.h"

namespace sinew {

// A convex polyhedron with at most `max_vertices` (≥ 4) vertices that contains `hull`
// (as convex_hull() makes it) and hence every point `hull` was made of. When `hull` has no
// more vertices than that, it is returned unchanged.
//
// Method: the intersection of F = max_vertices/2 + 2 half-spaces whose planes support `hull`
// (touch it without cutting it), which has at most 2F − 4 ≤ max_vertices corners (Euler's
// formula, every corner on at least three faces) and contains `hull` by construction.
// (1) Start from support planes that bound a region on their own, in `hull`'s principal
// frame: a box (6), or for budgets under 8 a triangular prism (5) or a tetrahedron (4).
// (2) Add `hull`'s face planes one at a time, each the one that cuts deepest into the corner
// farthest outside `hull` (the dual of Quickhull's farthest point), until there are F or no
// corner is outside. Corners come from the planes by polar duality and a convex hull.
// (3) Take the hull of the corners and check with exact predicates that it contains every
// vertex of `hull`; rounding of the corners can leave a vertex a hair outside, so grow the
// result about the centroid by a relative 1e-12 (doubling) until it does. The containment
// is exact, not approximate.
//
// Looseness (volume over that of `hull`, measured on 2000–20000-vertex hulls of spheres,
// ellipsoids and cubes): about 1.9 at 8 vertices, 1.6 at 16, 1.2–1.35 at 32, 1.1 at 64,
// 1.03 at 255; 9 at 4–5 vertices (a tetrahedron around a box), 2 for a box cut to 6–7.
// Throws sinew::Error when max_vertices < 4.
ConvexHull hull_with_vertex_budget(const ConvexHull& hull, int max_vertices);

}  // namespace sinew
