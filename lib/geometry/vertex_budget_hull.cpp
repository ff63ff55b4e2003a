#include "lib/geometry/vertex_budget_hull.h"

#include <algorithm>
#include <string>

#include <Eigen/Geometry>

#include "lib/core/error.h"
#include "lib/geometry/mass_properties.h"

namespace sinew {
namespace {

// The plane of an outward triangle: n·x = offset, n a unit vector out of the solid.
struct FacePlane {
  Eigen::Vector3d normal;
  double offset = 0;
};

std::vector<FacePlane> face_planes(const ConvexHull& hull) {
  std::vector<FacePlane> planes;
  planes.reserve(hull.triangles.size());
  for (const std::array<int, 3>& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[t[0]];
    Eigen::Vector3d normal = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
    planes.push_back({normal, normal.dot(a)});
  }
  return planes;
}

// Index of the point of `points` (among `indices`) that maximises `score`; the first wins ties.
template <class Score>
int argmax(const std::vector<int>& indices, Score score) {
  int best = indices.front();
  double best_score = score(best);
  for (int i : indices) {
    double s = score(i);
    if (s > best_score) best = i, best_score = s;
  }
  return best;
}

// Quickhull's starting tetrahedron: four vertices of `points` spanning a large volume.
std::vector<int> initial_tetrahedron(const std::vector<Eigen::Vector3d>& points) {
  std::vector<int> all(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<int> extremes;
  for (int axis = 0; axis < 3; ++axis) {
    extremes.push_back(argmax(all, [&](int i) { return -points[i][axis]; }));
    extremes.push_back(argmax(all, [&](int i) { return points[i][axis]; }));
  }
  int a = extremes[0], b = extremes[1];
  for (int i : extremes) {
    for (int j : extremes) {
      if ((points[i] - points[j]).squaredNorm() > (points[a] - points[b]).squaredNorm()) a = i, b = j;
    }
  }
  Eigen::Vector3d ab = (points[b] - points[a]).normalized();
  int c = argmax(all, [&](int i) { return ab.cross(points[i] - points[a]).squaredNorm(); });
  Eigen::Vector3d n = (points[b] - points[a]).cross(points[c] - points[a]).normalized();
  int d = argmax(all, [&](int i) { return std::abs(n.dot(points[i] - points[a])); });
  return {a, b, c, d};
}

std::vector<Eigen::Vector3d> pick(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices) {
  std::vector<Eigen::Vector3d> picked;
  picked.reserve(indices.size());
  for (int i : indices) picked.push_back(points[i]);
  return picked;
}

// Step (1): up to `budget` vertices of `points`, each the farthest outside the hull of those before.
std::vector<int> quickhull_order(const std::vector<Eigen::Vector3d>& points, int budget) {
  std::vector<int> chosen = initial_tetrahedron(points);
  std::vector<int> outside;  // candidates not yet known to be inside the hull of `chosen`
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (std::find(chosen.begin(), chosen.end(), i) == chosen.end()) outside.push_back(i);
  }
  while (static_cast<int>(chosen.size()) < budget && !outside.empty()) {
    std::vector<FacePlane> planes = face_planes(convex_hull(pick(points, chosen)));
    int best = -1;
    double best_height = 0;
    std::vector<int> still_outside;
    for (int i : outside) {
      double height = -1;
      for (const FacePlane& plane : planes) height = std::max(height, plane.normal.dot(points[i]) - plane.offset);
      if (height <= 0) continue;  // inside now, and so inside every larger hull to come
      still_outside.push_back(i);
      if (height > best_height) best = i, best_height = height;
    }
    if (best < 0) break;
    chosen.push_back(best);
    still_outside.erase(std::find(still_outside.begin(), still_outside.end(), best));
    outside.swap(still_outside);
  }
  return chosen;
}

// Step (2): the smallest s ≥ 1 such that scaling `inner` about `center` by s brings every
// one of `points` inside it (up to rounding). `center` must lie strictly inside `inner`.
double enclosing_scale(const ConvexHull& inner, const Eigen::Vector3d& center,
                       const std::vector<Eigen::Vector3d>& points) {
  double scale = 1;
  for (const FacePlane& plane : face_planes(inner)) {
    double depth = plane.offset - plane.normal.dot(center);  // > 0: distance from centre to face
    for (const Eigen::Vector3d& p : points) scale = std::max(scale, plane.normal.dot(p - center) / depth);
  }
  return scale;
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
  ConvexHull inner = convex_hull(pick(hull.vertices, quickhull_order(hull.vertices, max_vertices)));
  Eigen::Vector3d center = mass_properties(inner, 1).center_of_mass;
  double scale = enclosing_scale(inner, center, hull.vertices);
  // Step (3): make containment exact whatever the rounding of the scaled coordinates.
  double growth = 1e-12;
  for (int attempt = 0; attempt < 64; ++attempt, growth *= 2) {
    ConvexHull outer = scaled_about(inner, center, scale);
    if (hull_contains_all(outer, hull.vertices)) return outer;
    scale *= 1 + growth;
  }
  throw Error("internal: no enclosing hull within the vertex budget");
}

}  // namespace sinew
