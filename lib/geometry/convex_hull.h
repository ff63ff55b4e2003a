#pragma once
// Closed convex polyhedra (a bone's collision shape, §4.2.4) and their mass properties.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// A closed convex polyhedron in some frame F.
//   vertices   #V 3-vectors, positions in F (metres once in a rig)
//   triangles  #T index triples into vertices, wound counter-clockwise seen from outside
//              (so (b−a)×(c−a) points out of the solid)
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Mass properties of a solid of uniform density, in the frame F of its geometry.
struct MassProperties {
  double volume = 0;                                         // m³
  double mass = 0;                                           // kg
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // p_FoCm_F, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre of mass, F's axes, kg·m²
};

// The convex hull of `points` (#P 3-vectors in F): every point lies inside or on it, its
// vertices are input points, and its triangles are wound outward. The output is canonical:
// vertices in the order they first appear in `points`, each triangle starting at its lowest
// index, triangles sorted. Throws sinew::Error (without a location) when a point is not
// finite or the points span no volume: fewer than four distinct points, or all of them on a
// line or a plane (judged with exact predicates).
ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points);

// Whether every one of `points` lies inside `hull` or on its boundary, decided exactly (no
// rounding) for the doubles as given. `hull` must be convex and wound outward, as
// convex_hull() makes it.
bool hull_contains_all(const ConvexHull& hull, const std::vector<Eigen::Vector3d>& points);

}  // namespace sinew
