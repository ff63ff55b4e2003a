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
  double volume = 0;                                       // m³
  double mass = 0;                                         // kg
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // p_FoCm_F, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // about the centre of mass, F's axes, kg·m²
};

}  // namespace sinew

namespace sinew {

// The convex hull of `points` (#P 3-vectors): every point lies inside or on it, its vertices
// are input points, and its triangles are wound outward. Throws sinew::Error when the points
// span no volume: fewer than four distinct points, or all of them on a line or a plane.
ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points);

}  // namespace sinew
