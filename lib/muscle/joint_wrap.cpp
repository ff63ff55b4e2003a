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
// about the origin, on the side `sign`: (p × t)·u has the sign of `sign`.
Eigen::Vector3d tangent_point(const Eigen::Vector3d& p, const Eigen::Vector3d& u, double R, int sign) {
  const double rho2 = p.squaredNorm();
  return (R * R / rho2) * p + sign * (R / rho2) * std::sqrt(rho2 - R * R) * u.cross(p);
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
  if (side * signed_axis_distance(p_parent, p_child, O, u) >= R) return std::nullopt;
  const Eigen::Vector3d a = in_plane(p_parent, O, u), b = in_plane(p_child, O, u);
  if (!(a.squaredNorm() > R * R && b.squaredNorm() > R * R)) return std::nullopt;
  // Travelling from the parent's point the tendon turns about u by `side` onto the cylinder,
  // and by `side` again off it to the child's point: (t2 × (b − t2))·u = (t2 × b)·u.
  const Eigen::Vector3d t2 = tangent_point(b, u, R, -side);
  const double approach = std::sqrt(a.squaredNorm() - R * R), leave = std::sqrt(b.squaredNorm() - R * R);
  const double h_parent = (p_parent - O).dot(u), h_child = (p_child - O).dot(u);
  const double h_exit = h_child + (h_parent - h_child) * leave / (approach + leave);
  return O + t2 + h_exit * u;
}

}  // namespace sinew
