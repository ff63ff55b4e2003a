#include "lib/geometry/ray_hull.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "lib/core/error.h"

namespace sinew {
namespace {

// The plane of a hull triangle: outward unit normal n and offset d, inside is n·x ≤ d.
struct FacePlane {
  Eigen::Vector3d normal;
  double offset;
};

// One plane per triangle of non-zero area.
std::vector<FacePlane> face_planes(const ConvexHull& hull) {
  std::vector<FacePlane> planes;
  planes.reserve(hull.triangles.size());
  for (const std::array<int, 3>& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[t[0]];
    Eigen::Vector3d n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
    double length = n.norm();
    if (length == 0) continue;
    n /= length;
    planes.push_back({n, n.dot(a)});
  }
  return planes;
}

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g mm", metres * 1000);
  return text;
}

}  // namespace

double hull_size(const ConvexHull& hull) {
  if (hull.vertices.empty()) return 0;
  Eigen::Vector3d low = hull.vertices.front(), high = hull.vertices.front();
  for (const Eigen::Vector3d& v : hull.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  return (high - low).norm();
}

double distance_outside(const ConvexHull& hull, const Eigen::Vector3d& p) {
  double outside = -std::numeric_limits<double>::infinity();
  for (const FacePlane& plane : face_planes(hull)) outside = std::max(outside, plane.normal.dot(p) - plane.offset);
  return outside;
}

std::optional<double> line_hull_exit(const ConvexHull& hull, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction, double tolerance) {
  // Clip the line against each face's half-space: entering through faces it runs into
  // (n·u < 0), leaving through faces it runs out of (n·u > 0).
  double enter = -std::numeric_limits<double>::infinity();
  double exit = std::numeric_limits<double>::infinity();
  for (const FacePlane& plane : face_planes(hull)) {
    double along = plane.normal.dot(direction);
    double gap = plane.offset - plane.normal.dot(origin);  // ≥ 0 while the origin is inside this plane
    if (std::abs(along) < 1e-12) {
      if (gap < -tolerance) return std::nullopt;  // parallel to the face, outside it
      continue;
    }
    double t = gap / along;
    if (along > 0) {
      exit = std::min(exit, t);
    } else {
      enter = std::max(enter, t);
    }
  }
  if (!std::isfinite(exit) || enter > exit + tolerance) return std::nullopt;
  return exit;
}

// eq. 4.13–4.16
HullLocator project_locator_onto_hull(const ConvexHull& hull, const Eigen::Vector3d& foot,
                                      const Eigen::Vector3d& y_axis, double tolerance) {
  double length = y_axis.norm();
  if (!(length > 0)) throw Error("the locator's y axis has zero length");
  Eigen::Vector3d direction = y_axis / length;  // eq. 4.13–4.15: V_dir = M_loc·(0, y, 0) − F_p, normalised
  double outside = distance_outside(hull, foot);
  if (outside > tolerance) {
    throw Error("the locator's foot lies " + millimetres(outside) + " outside the hull (tolerance " +
                millimetres(tolerance) + ")");
  }
  std::optional<double> t = line_hull_exit(hull, foot, direction, tolerance);
  if (!t) throw Error("the ray from the locator's foot along its y axis misses the hull");
  // A foot inside or on the hull has t ≥ 0; a foot just outside may sit a little beyond the
  // exit face, and comes back onto it.
  if (*t < -tolerance) {
    throw Error("the locator's foot lies " + millimetres(-*t) + " beyond the hull along its y axis (tolerance " +
                millimetres(tolerance) + ")");
  }
  return {foot + *t * direction, direction};  // eq. 4.16
}

}  // namespace sinew
