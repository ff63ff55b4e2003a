#pragma once
// A convex hull cut down to a vertex budget that still encloses every point of the original
// (physics engines limit hull size: PhysX takes at most 255 vertices, §4.2.4).

#include "lib/geometry/convex_hull.h"

namespace sinew {

// A convex polyhedron with at most `max_vertices` (≥ 4) vertices that contains `hull`
// (as convex_hull() makes it) and hence every point `hull` was made of. When `hull` has no
// more vertices than that, it is returned unchanged.
//
// Method: (1) pick max_vertices of hull's vertices in Quickhull order: start from a large
// tetrahedron (the two farthest apart of the six axis-extreme vertices, the vertex farthest
// from their line, the vertex farthest from their plane), then repeatedly add the vertex
// farthest outside the hull K of those picked so far (largest distance above one of K's face
// planes). (2) Scale K about its centre of volume c by the smallest s ≥ 1 that brings every
// vertex of `hull` inside: s = max over vertices v and faces f of n_f·(v − c) / n_f·(a_f − c).
// (3) Recompute the hull of the scaled vertices and check with exact predicates that it
// contains every vertex of `hull`; if rounding left one a hair outside, grow s by a relative
// 1e-12 (doubling) and check again. The containment is therefore exact, not approximate.
//
// Looseness: the result's volume is s³·vol(K), where vol(K) ≤ vol(hull) ≤ s³·vol(K); s
// shrinks as the budget grows (see formats/hulls.md for measured volume ratios).
// Throws sinew::Error when max_vertices < 4.
ConvexHull hull_with_vertex_budget(const ConvexHull& hull, int max_vertices);

}  // namespace sinew
