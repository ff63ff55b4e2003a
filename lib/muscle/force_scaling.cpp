#include "lib/muscle/force_scaling.h"

namespace sinew {
namespace {

// The unit vector from a to b, or zero when they (nearly) coincide.
Eigen::Vector3d unit_from_to(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  return length > 1e-12 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::Zero();
}

}  // namespace

double muscle_tension(double activation, double force_magnitude) { return activation * force_magnitude; }

double strand_tension(double group_tension, int strand_count) { return group_tension / strand_count; }

Eigen::Vector3d tangent_to_preceding(const Eigen::Vector3d& p_locator, const Eigen::Vector3d& p_preceding) {
  return unit_from_to(p_locator, p_preceding);
}

Eigen::Vector3d thesis_locator_force(double tension, const Eigen::Vector3d& normal, const Eigen::Vector3d& tangent) {
  return tension * (normal + tangent);
}

Eigen::Vector3d via_point_pull(double tension, const Eigen::Vector3d& p_from, const Eigen::Vector3d& p_to) {
  return tension * unit_from_to(p_to, p_from);
}

}  // namespace sinew
