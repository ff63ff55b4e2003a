#include "lib/paths/joint_wrap.h"

#include <algorithm>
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

// The 2D cross product.
double cross(const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
  return x.x() * y.y() - x.y() * y.x();
}

// Whether the segments p1–p2 and p3–p4 cross (MuJoCo's is_intersect).
bool segments_cross(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& p3,
                    const Eigen::Vector2d& p4) {
  const Eigen::Vector2d a = p2 - p1, b = p4 - p3;
  const double det = cross(a, b);
  if (std::abs(det) < 1e-15) return false;
  const double s = det > 0 ? 1 : -1;
  const Eigen::Vector2d w = p1 - p3, d = p2 - p4;
  return cross(b, w) * s >= 0 && cross(b, d) * s < 0 && cross(a, w) * s >= 0 && cross(a, d) * s < 0;
}

}  // namespace

double signed_axis_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& O, const Eigen::Vector3d& u) {
  const Eigen::Vector3d a2 = in_plane(a, O, u), d = in_plane(b, O, u) - a2;
  const double length = d.norm();
  return length > 1e-15 ? a2.cross(d).dot(u) / length : 0.0;
}

std::optional<WrapTangents> wrap_tangents(const Eigen::Vector3d& p_from,
                                          const Eigen::Vector3d& p_to, const Eigen::Vector3d& O,
                                          const Eigen::Vector3d& u, double radius,
                                          const Eigen::Vector3d& toward_side) {
  // In the cylinder's frame: x towards the side, y = u × x, z along u (MuJoCo's geom frame,
  // turned about z so that its side site lies along x).
  const Eigen::Vector3d& x = toward_side;
  const Eigen::Vector3d y = u.cross(x);
  const Eigen::Vector3d r_from = p_from - O, r_to = p_to - O;
  const Eigen::Vector2d a(r_from.dot(x), r_from.dot(y)), b(r_to.dot(x), r_to.dot(y));
  const double R = radius, R2 = R * R;
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm();
  if (!(a2 >= R2 && b2 >= R2 && R > 1e-15)) return std::nullopt;  // an end within the radius
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  if (!(length2 >= 1e-15)) return std::nullopt;
  // Straight where the segment's point nearest the axis lies outside the cylinder, on the side.
  const Eigen::Vector2d nearest = a + std::clamp(-d.dot(a) / length2, 0.0, 1.0) * d;
  if (nearest.squaredNorm() > R2 && nearest.x() >= 0) return std::nullopt;
  // The two ways round: the tangents from both ends on one side of the axis, or on the other.
  // Taken: the one whose touching points lie more towards the side, unless its tangents cross.
  const double approach = std::sqrt(a2 - R2), leave = std::sqrt(b2 - R2);
  Eigen::Vector2d touch[2][2];
  double goodness[2];
  for (int i = 0; i < 2; ++i) {
    const double sign = i == 0 ? 1 : -1;
    touch[i][0] = (R2 * a + sign * R * approach * Eigen::Vector2d(a.y(), -a.x())) / a2;
    touch[i][1] = (R2 * b + sign * R * leave * Eigen::Vector2d(-b.y(), b.x())) / b2;
    const Eigen::Vector2d middle = touch[i][0] + touch[i][1];
    goodness[i] =
        segments_cross(a, touch[i][0], b, touch[i][1]) ? -10000 : middle.x() / middle.norm();
  }
  const int i = goodness[0] > goodness[1] ? 0 : 1;
  const Eigen::Vector2d &t_from = touch[i][0], &t_to = touch[i][1];
  if (segments_cross(a, t_from, b, t_to)) return std::nullopt;
  // The arc between the touching points, the way round taken (MuJoCo's length_circle).
  const double turn = -cross(t_from, t_to);
  double angle = std::atan2(std::abs(turn), t_from.dot(t_to));
  if (angle > 1e-6 && ((turn > 0 && i == 1) || (turn < 0 && i == 0))) angle = 2 * M_PI - angle;
  // Heights along u in proportion along the path unrolled: the tangents (each as long as its
  // end's distance past the radius, `approach` and `leave`) and the arc.
  const double arc = R * angle;
  const double h_from = r_from.dot(u), h_to = r_to.dot(u);
  const double total = approach + arc + leave;
  const double h_touch_from = h_from + (h_to - h_from) * approach / total;
  const double h_touch_to = h_from + (h_to - h_from) * (approach + arc) / total;
  return WrapTangents{O + t_from.x() * x + t_from.y() * y + h_touch_from * u,
                      O + t_to.x() * x + t_to.y() * y + h_touch_to * u, arc};
}

}  // namespace sinew
