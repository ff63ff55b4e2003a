#include "lib/geometry/vertex_budget_hull.h"

#include <algorithm>
#include <map>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "lib/core/error.h"
#include "lib/geometry/mass_properties.h"

namespace sinew {
namespace {

// The half-space n·x ≤ offset, n a unit vector pointing out.
struct HalfSpace {
  Eigen::Vector3d normal;
  double offset = 0;
  double height(const Eigen::Vector3d& x) const { return normal.dot(x) - offset; }  // > 0: outside
};

// The half-spaces of a hull's triangles (coplanar triangles give the same one).
std::vector<HalfSpace> face_half_spaces(const ConvexHull& hull) {
  std::vector<HalfSpace> faces;
  faces.reserve(hull.triangles.size());
  for (const std::array<int, 3>& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[t[0]];
    Eigen::Vector3d normal = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
    faces.push_back({normal, normal.dot(a)});
  }
  return faces;
}

// The half-space bounded by the support plane of `hull` with outward normal `direction`.
HalfSpace support(const ConvexHull& hull, const Eigen::Vector3d& direction) {
  HalfSpace h{direction.normalized(), 0};
  h.offset = h.normal.dot(hull.vertices.front());
  for (const Eigen::Vector3d& v : hull.vertices) h.offset = std::max(h.offset, h.normal.dot(v));
  return h;
}

// Support half-spaces that bound a region around `hull` on their own, as few as the budget
// allows: in the hull's principal frame, 4 (a tetrahedron), 5 (a triangular prism along the
// longest axis) or 6 (a box). Directions are divided by the hull's extents, so that a long
// bone gets a long tetrahedron or prism.
std::vector<HalfSpace> bounding_half_spaces(const ConvexHull& hull, const Eigen::Vector3d& center,
                                            int count) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(mass_properties(hull, 1).inertia);
  Eigen::Matrix3d R =
      principal.eigenvectors();  // columns: principal axes, longest first (smallest moment)
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : hull.vertices)
    extent = extent.cwiseMax((R.transpose() * (v - center)).cwiseAbs());
  std::vector<Eigen::Vector3d>
      directions;  // in the principal frame, before dividing by the extents
  if (count == 4) {
    directions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  } else if (count == 5) {
    directions = {{1, 0, 0}, {-1, 0, 0}};
    for (double angle : {M_PI / 2, M_PI / 2 + 2 * M_PI / 3, M_PI / 2 + 4 * M_PI / 3}) {
      directions.emplace_back(0, std::cos(angle), std::sin(angle));
    }
  } else {
    for (int axis = 0; axis < 3; ++axis) {
      directions.push_back(Eigen::Vector3d::Unit(axis));
      directions.push_back(-Eigen::Vector3d::Unit(axis));
    }
  }
  std::vector<HalfSpace> half_spaces;
  for (const Eigen::Vector3d& d : directions)
    half_spaces.push_back(support(hull, R * d.cwiseQuotient(extent)));
  return half_spaces;
}

// A vertex of an intersection of half-spaces: where three of their planes meet.
struct Corner {
  Eigen::Vector3d position;
  std::array<int, 3> planes;  // indices into the half-spaces, ascending
};

// The corners of the intersection of `half_spaces`, which must be bounded and hold `center`
// strictly inside. By polar duality about `center`, half-space n·x ≤ d becomes the point
// n/(d − n·center), the intersection's faces the dual points' hull's vertices, and its
// corners that hull's triangles. (A corner where more than three planes meet comes once per
// triangle around it.)
std::vector<Corner> corners_of(const std::vector<HalfSpace>& half_spaces,
                               const Eigen::Vector3d& center) {
  std::vector<Eigen::Vector3d> dual;
  std::map<std::array<double, 3>, int> index_of;
  for (std::size_t i = 0; i < half_spaces.size(); ++i) {
    const HalfSpace& h = half_spaces[i];
    dual.push_back(h.normal / -h.height(center));
    index_of.emplace(std::array<double, 3>{dual.back().x(), dual.back().y(), dual.back().z()},
                     static_cast<int>(i));
  }
  ConvexHull polar = convex_hull(dual);
  std::vector<Corner> corners;
  for (const std::array<int, 3>& t : polar.triangles) {
    Corner corner;
    Eigen::Matrix3d normals;
    Eigen::Vector3d offsets;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& y = polar.vertices[t[k]];
      corner.planes[k] = index_of.at({y.x(), y.y(), y.z()});
      normals.row(k) = half_spaces[corner.planes[k]].normal;
      offsets[k] = half_spaces[corner.planes[k]].offset;
    }
    std::sort(corner.planes.begin(), corner.planes.end());
    corner.position = normals.partialPivLu().solve(offsets);
    corners.push_back(corner);
  }
  return corners;
}

// Half-spaces of hull's faces, added one by one to `half_spaces` until there are `count`:
// each time the face that cuts deepest into the corner farthest outside the hull (the dual of
// Quickhull's farthest point). Stops early when no corner is more than `tolerance` outside.
void add_deepest_cuts(const std::vector<HalfSpace>& faces, const Eigen::Vector3d& center,
                      std::size_t count, double tolerance, std::vector<HalfSpace>& half_spaces) {
  struct Cut {
    double depth;
    int face;
  };
  std::map<std::array<int, 3>, Cut>
      cut_of;  // a corner's deepest cut, by its planes (which never move)
  while (half_spaces.size() < count) {
    Cut best{tolerance, -1};
    for (const Corner& corner : corners_of(half_spaces, center)) {
      auto found = cut_of.find(corner.planes);
      if (found == cut_of.end()) {
        Cut cut{-1, -1};
        for (std::size_t f = 0; f < faces.size(); ++f) {
          double depth = faces[f].height(corner.position);
          if (depth > cut.depth) cut = {depth, static_cast<int>(f)};
        }
        found = cut_of.emplace(corner.planes, cut).first;
      }
      if (found->second.depth > best.depth) best = found->second;
    }
    if (best.face < 0) return;
    half_spaces.push_back(faces[best.face]);
  }
}

// The distinct corner positions: corners closer than `tolerance` are one.
std::vector<Eigen::Vector3d> distinct_positions(const std::vector<Corner>& corners,
                                                double tolerance) {
  std::vector<Eigen::Vector3d> positions;
  for (const Corner& corner : corners) {
    bool known = std::any_of(positions.begin(), positions.end(), [&](const Eigen::Vector3d& p) {
      return (p - corner.position).lpNorm<Eigen::Infinity>() <= tolerance;
    });
    if (!known) positions.push_back(corner.position);
  }
  return positions;
}

ConvexHull scaled_about(const ConvexHull& hull, const Eigen::Vector3d& center, double scale) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(hull.vertices.size());
  for (const Eigen::Vector3d& v : hull.vertices) points.push_back(center + scale * (v - center));
  return convex_hull(points);
}

}  // namespace

ConvexHull hull_with_vertex_budget(const ConvexHull& hull, int max_vertices) {
  if (max_vertices < 4) {
    throw Error("a hull needs at least 4 vertices, the budget is " + std::to_string(max_vertices));
  }
  if (static_cast<int>(hull.vertices.size()) <= max_vertices) return hull;
  Eigen::Vector3d center = mass_properties(hull, 1).center_of_mass;
  double size = 0;
  for (const Eigen::Vector3d& v : hull.vertices)
    size = std::max(size, (v - center).lpNorm<Eigen::Infinity>());
  double tolerance = 1e-12 * size;

  // A polyhedron of F faces has at most 2F − 4 vertices (Euler, every vertex on ≥ 3 faces).
  std::size_t faces = static_cast<std::size_t>(max_vertices) / 2 + 2;
  std::vector<HalfSpace> half_spaces =
      bounding_half_spaces(hull, center, static_cast<int>(std::min<std::size_t>(faces, 6)));
  add_deepest_cuts(face_half_spaces(hull), center, faces, tolerance, half_spaces);

  // Rounding can split a corner where four planes meet into nearby ones: drop the latest
  // cuts until the corners fit the budget (the bounding half-spaces alone always do).
  ConvexHull outer;
  for (;; half_spaces.pop_back()) {
    outer = convex_hull(distinct_positions(corners_of(half_spaces, center), 1e3 * tolerance));
    if (static_cast<int>(outer.vertices.size()) <= max_vertices) break;
  }
  // Every plane supports the hull, so the hull's vertices lie on the corners' hull up to
  // rounding: grow it about the centre until exact predicates say it holds all of them.
  double growth = 1e-12;
  for (int attempt = 0; attempt < 64; ++attempt, growth *= 2) {
    if (hull_contains_all(outer, hull.vertices)) return outer;
    outer = scaled_about(outer, center, 1 + growth);
  }
  throw Error("internal: no enclosing hull within the vertex budget");
}

}  // namespace sinew
