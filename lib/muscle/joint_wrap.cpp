#include "lib/muscle/joint_wrap.h"

#include <cmath>

#include <Eigen/Geometry>

namespace sinew {
namespace {

// The projection of p − O onto the plane normal to u.
Eigen::Vector3d in_plane(const Eigen::Vector3d& p, const Eigen::Vector3d& O,
                         const Eigen::Vector3d& u) {
  const Eigen::Vector3d r = p - O;
  return r - r.dot(u) * u;
}

}  // namespace

double signed_axis_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& O, const Eigen::Vector3d& u) {
  const Eigen::Vector3d a2 = in_plane(a, O, u), d = in_plane(b, O, u) - a2;
  const double length = d.norm();
  return length > 1e-15 ? a2.cross(d).dot(u) / length : 0.0;
}

}  // namespace sinew
