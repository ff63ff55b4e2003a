#pragma once
// Rays against convex hulls: moving a muscle locator onto its bone's hull (§4.3.4,
// eq. 4.13–4.16).

#include <optional>

#include <Eigen/Core>

#include "lib/geometry/convex_hull.h"

namespace sinew {

// The length of the diagonal of the hull's axis-aligned bounding box (its unit): the scale
// that tolerances on the hull are measured against.
double hull_size(const ConvexHull& hull);

// How far p (a 3-vector in the hull's frame) lies outside the hull's face planes: the
// largest signed distance from a face's plane, positive outside, ≤ 0 inside, 0 on the
// surface. Outside, it is a lower bound of the distance to the hull (exact where the
// nearest point lies inside a face).
double distance_outside(const ConvexHull& hull, const Eigen::Vector3d& p);

// Where the line origin + t·direction (t any real; origin and direction 3-vectors in the
// hull's frame, direction of unit length) leaves the hull: the largest t whose point is in
// the hull, or nullopt when the line misses it by more than `tolerance` (a length).
std::optional<double> line_hull_exit(const ConvexHull& hull, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction, double tolerance);

// Where the ray origin + t·direction (t ≥ 0; origin and direction 3-vectors in the hull's
// frame, direction of unit length) first meets the hull's surface: the t where it enters the
// hull, or from inside the hull the t where it leaves; nullopt when it misses the hull.
std::optional<double> ray_hull_hit(const ConvexHull& hull, const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction);

// A locator on its bone's hull, in the hull's frame.
struct HullLocator {
  Eigen::Vector3d point;   // on the hull's surface
  Eigen::Vector3d normal;  // the locator's y axis, unit length
};

// Eq. 4.13–4.16: the locator whose frame has its foot F_p at `foot` and y axis `y_axis`
// (3-vectors in the hull's frame; y_axis of any non-zero length) moves to P_new, the point
// where the ray from F_p along V_dir = y_axis/|y_axis| leaves the hull:
// P_new = F_p + t·V_dir (eq. 4.16, with P_rayhit the offset t·V_dir along the ray). A foot
// up to `tolerance` (a length) outside the hull still works (it moves back onto the
// surface); a foot farther outside, a ray that misses the hull, or a zero y axis is a
// sinew::Error saying which (lengths in mm, taking the frame's unit as metres).
HullLocator project_locator_onto_hull(const ConvexHull& hull, const Eigen::Vector3d& foot,
                                      const Eigen::Vector3d& y_axis, double tolerance);

// The point of the hull's surface nearest to p (3-vectors in the hull's frame), p outside
// the hull or on it.
Eigen::Vector3d nearest_surface_point(const ConvexHull& hull, const Eigen::Vector3d& p);

// A locator for a tendon point given as such (an MJCF site: where the tendon runs, not a foot
// on the bone), so that point + height·normal is the tendon point again:
//   outside the hull: the nearest surface point, the unit direction from it to the tendon
//   point, and their distance as the height;
//   inside the hull or within `tolerance` (a length) of its surface: the tendon point itself,
//   height 0, and the outward normal of the face plane nearest to it.
struct HullTendonLocator {
  Eigen::Vector3d point;   // in the hull's frame
  Eigen::Vector3d normal;  // unit
  double height = 0;       // ≥ 0
};
HullTendonLocator locator_for_tendon_point(const ConvexHull& hull,
                                           const Eigen::Vector3d& tendon_point, double tolerance);

}  // namespace sinew
