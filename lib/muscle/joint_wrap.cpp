#include "lib/muscle/joint_wrap.h"

#include <cmath>

#include <Eigen/Geometry>

namespace sinew {
namespace {

// The projection of p − O onto the plane normal to u.
Eigen::Vector3d in_plane(const Eigen::Vector3d& p, const Eigen::Vector3d& O, const Eigen::Vector3d& u) {
  const Eigen::Vector3d r = p - O;
  return r - r.dot(u) * u;
}

// Where the tangent from p (in the plane normal to u, |p| > R) touches the circle of radius R
// about the origin, on the side `sign`: (p × t)·u has the sign of `sign`. `rho2` is |p|²,
// `tangent` the tangent's length √(|p|² − R²).
Eigen::Vector3d tangent_point(const Eigen::Vector3d& p, double rho2, double tangent, const Eigen::Vector3d& u,
                              double R, int sign) {
  const double scale = R / rho2;
  return (scale * R) * p + (sign * scale * tangent) * u.cross(p);
}

}  // namespace

double signed_axis_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& O,
                            const Eigen::Vector3d& u) {
  const Eigen::Vector3d a2 = in_plane(a, O, u), d = in_plane(b, O, u) - a2;
  const double length = d.norm();
  return length > 1e-15 ? a2.cross(d).dot(u) / length : 0.0;
}

std::optional<Eigen::Vector3d> wrap_exit_point(const Eigen::Vector3d& p_parent, const Eigen::Vector3d& p_child,
                                               const Eigen::Vector3d& O, const Eigen::Vector3d& u, double radius,
                                               int side) {
  const double R = radius;
  const Eigen::Vector3d r_parent = p_parent - O, r_child = p_child - O;
  const double h_parent = r_parent.dot(u), h_child = r_child.dot(u);
  const Eigen::Vector3d a = r_parent - h_parent * u, b = r_child - h_child * u;  // in the plane normal to u
  const Eigen::Vector3d d = b - a;
  const double length2 = d.squaredNorm();
  // The line clears the cylinder: signed_axis_distance(p_parent, p_child)·side ≥ R, that is
  // side·(a × d)·u ≥ R·|d| (squared: no root on this path, taken every step).
  const double arm = side * a.cross(d).dot(u);
  if (!(length2 > 1e-30) || (arm >= 0 && arm * arm >= R * R * length2)) return std::nullopt;
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm();
  if (!(a2 > R * R && b2 > R * R)) return std::nullopt;
  // Travelling from the parent's point the tendon turns about u by `side` onto the cylinder,
  // and by `side` again off it to the child's point: (t2 × (b − t2))·u = (t2 × b)·u.
  const double approach = std::sqrt(a2 - R * R), leave = std::sqrt(b2 - R * R);
  const Eigen::Vector3d t2 = tangent_point(b, b2, leave, u, R, -side);
  const double h_exit = h_child + (h_parent - h_child) * leave / (approach + leave);
  return O + t2 + h_exit * u;
}

}  // namespace sinew
