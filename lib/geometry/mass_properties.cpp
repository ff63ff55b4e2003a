#include "lib/geometry/mass_properties.h"

#include <Eigen/Geometry>

namespace sinew {

MassProperties mass_properties(const ConvexHull& hull, double density) {
  // Split the solid into tetrahedra (r, a, b, c), one per triangle, from a reference point
  // r inside it (the mean vertex, which keeps the numbers small). For a tetrahedron with
  // one vertex at the origin and signed volume V = a·(b×c)/6:
  //   ∫ x dV    = V (a + b + c) / 4
  //   ∫ x xᵀ dV = V/20 (a aᵀ + b bᵀ + c cᵀ + s sᵀ),  s = a + b + c
  // Summed over the triangles these are the moments of the whole solid (divergence theorem).
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : hull.vertices) reference += v;
  if (!hull.vertices.empty()) reference /= static_cast<double>(hull.vertices.size());

  double volume = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
  for (const std::array<int, 3>& t : hull.triangles) {
    Eigen::Vector3d a = hull.vertices[t[0]] - reference;
    Eigen::Vector3d b = hull.vertices[t[1]] - reference;
    Eigen::Vector3d c = hull.vertices[t[2]] - reference;
    double v = a.dot(b.cross(c)) / 6;
    Eigen::Vector3d s = a + b + c;
    volume += v;
    first_moment += v * s / 4;
    second_moment +=
        v / 20 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }

  MassProperties result;
  result.volume = volume;
  result.mass = density * volume;
  Eigen::Vector3d centroid =
      volume != 0 ? Eigen::Vector3d(first_moment / volume) : Eigen::Vector3d::Zero();
  result.center_of_mass = reference + centroid;
  // Move the second moment to the centre of mass (parallel axis), then I = ρ(tr(C)·1 − C).
  Eigen::Matrix3d covariance = second_moment - volume * centroid * centroid.transpose();
  result.inertia = density * (covariance.trace() * Eigen::Matrix3d::Identity() - covariance);
  return result;
}

}  // namespace sinew
