#include "lib/geometry/ray_hull.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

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

// The t interval [enter, exit] of the line origin + t·direction inside the hull, or nullopt
// when the line misses it by more than `tolerance` (line_hull_exit's arguments).
std::optional<std::pair<double, double>> line_hull_span(const ConvexHull& hull,
                                                        const Eigen::Vector3d& origin,
                                                        const Eigen::Vector3d& direction,
                                                        double tolerance) {
  // Clip the line against each face's half-space: entering through faces it runs into
  // (n·u < 0), leaving through faces it runs out of (n·u > 0).
  double enter = -std::numeric_limits<double>::infinity();
  double exit = std::numeric_limits<double>::infinity();
  for (const FacePlane& plane : face_planes(hull)) {
    double along = plane.normal.dot(direction);
    double gap =
        plane.offset - plane.normal.dot(origin);  // ≥ 0 while the origin is inside this plane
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
  return std::pair{enter, exit};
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
  for (const FacePlane& plane : face_planes(hull))
    outside = std::max(outside, plane.normal.dot(p) - plane.offset);
  return outside;
}

std::optional<double> line_hull_exit(const ConvexHull& hull, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction, double tolerance) {
  const auto span = line_hull_span(hull, origin, direction, tolerance);
  if (!span) return std::nullopt;
  return span->second;
}

std::optional<double> ray_hull_hit(const ConvexHull& hull, const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction) {
  const auto span = line_hull_span(hull, origin, direction, 0);
  if (!span || span->second < 0) return std::nullopt;  // missed, or the hull is behind
  return span->first >= 0 ? span->first : span->second;
}

// eq. 4.13–4.16
HullLocator project_locator_onto_hull(const ConvexHull& hull, const Eigen::Vector3d& foot,
                                      const Eigen::Vector3d& y_axis, double tolerance) {
  double length = y_axis.norm();
  if (!(length > 0)) throw Error("the locator's y axis has zero length");
  Eigen::Vector3d direction =
      y_axis / length;  // eq. 4.13–4.15: V_dir = M_loc·(0, y, 0) − F_p, normalised
  double outside = distance_outside(hull, foot);
  if (outside > tolerance) {
    throw Error("the locator's foot lies " + millimetres(outside) +
                " outside the hull (tolerance " + millimetres(tolerance) + ")");
  }
  std::optional<double> t = line_hull_exit(hull, foot, direction, tolerance);
  if (!t) throw Error("the ray from the locator's foot along its y axis misses the hull");
  // A foot inside or on the hull has t ≥ 0; a foot just outside may sit a little beyond the
  // exit face, and comes back onto it.
  if (*t < -tolerance) {
    throw Error("the locator's foot lies " + millimetres(-*t) +
                " beyond the hull along its y axis (tolerance " + millimetres(tolerance) + ")");
  }
  return {foot + *t * direction, direction};  // eq. 4.16
}

namespace {

// The point of triangle abc nearest to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d nearest_triangle_point(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

}  // namespace

Eigen::Vector3d nearest_surface_point(const ConvexHull& hull, const Eigen::Vector3d& p) {
  Eigen::Vector3d nearest = hull.vertices.front();
  double best = std::numeric_limits<double>::infinity();
  for (const std::array<int, 3>& t : hull.triangles) {
    Eigen::Vector3d q =
        nearest_triangle_point(p, hull.vertices[t[0]], hull.vertices[t[1]], hull.vertices[t[2]]);
    double distance = (q - p).squaredNorm();
    if (distance < best) {
      best = distance;
      nearest = q;
    }
  }
  return nearest;
}

HullTendonLocator locator_for_tendon_point(const ConvexHull& hull,
                                           const Eigen::Vector3d& tendon_point, double tolerance) {
  HullTendonLocator locator;
  locator.point = tendon_point;
  // distance_outside() is a lower bound of the distance to the hull: beyond the tolerance,
  // the nearest surface point is farther still.
  if (distance_outside(hull, tendon_point) > tolerance) {
    Eigen::Vector3d offset = tendon_point - nearest_surface_point(hull, tendon_point);
    locator.height = offset.norm();
    locator.normal = offset / locator.height;
    locator.point = tendon_point - offset;
    return locator;
  }
  double nearest = -std::numeric_limits<double>::infinity();
  for (const FacePlane& plane : face_planes(hull)) {
    double signed_distance = plane.normal.dot(tendon_point) - plane.offset;
    if (signed_distance > nearest) {
      nearest = signed_distance;
      locator.normal = plane.normal;
    }
  }
  return locator;
}

}  // namespace sinew
