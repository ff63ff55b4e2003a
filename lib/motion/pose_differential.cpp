#include "lib/motion/pose_differential.h"

#include <Eigen/Geometry>

#include "lib/core/error.h"

namespace sinew {

Eigen::Vector3d direction_angles(const Eigen::Vector3d& v) {
  if (v.squaredNorm() == 0) throw Error("a zero-length vector has no direction angles");
  return {std::atan2(std::hypot(v.y(), v.z()), v.x()), std::atan2(std::hypot(v.x(), v.z()), v.y()),
          std::atan2(std::hypot(v.x(), v.y()), v.z())};
}

double rms_differential(const std::vector<Eigen::Vector3d>& angles_a,
                        const std::vector<Eigen::Vector3d>& angles_b) {
  if (angles_a.size() != angles_b.size()) {
    throw Error("chains of different lengths: " + std::to_string(angles_a.size()) + " and " +
                std::to_string(angles_b.size()) +
                " vectors (the pose differential pairs them one to one)");
  }
  if (angles_a.empty()) throw Error("empty chains have no pose differential");
  double sum = 0;
  for (std::size_t i = 0; i < angles_a.size(); ++i) {
    double e = epsilon_prime(angle_differences(angles_a[i], angles_b[i]));
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(angles_a.size()));
}

Eigen::Matrix3d root_vector_basis(const Eigen::Vector3d& v_R) {
  if (v_R.squaredNorm() == 0) throw Error("a zero-length root vector gives no local basis");
  Eigen::Vector3d e1 = v_R.normalized();
  Eigen::Vector3d axis =
      std::abs(e1.y()) > 0.95 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  Eigen::Vector3d e2 = (axis - axis.dot(e1) * e1).normalized();
  Eigen::Matrix3d M_b;
  M_b.col(0) = e1;
  M_b.col(1) = e2;
  M_b.col(2) = e1.cross(e2);
  return M_b;
}

Eigen::Matrix3d chain_basis(const VectorChain& chain, PoseSpace space) {
  switch (space) {
    case PoseSpace::Global:
      break;
    case PoseSpace::LocalRootVector:
      if (chain.vectors.empty()) throw Error("an empty chain has no root vector");
      return root_vector_basis(chain.vectors.front().coords);
    case PoseSpace::LocalRootFrame:
      if (!chain.R_WR) {
        throw Error("chain " + std::to_string(chain.id) + " carries no root frame (<rootframe>)");
      }
      return *chain.R_WR;
  }
  return Eigen::Matrix3d::Identity();
}

std::vector<Eigen::Vector3d> chain_angles(const VectorChain& chain, PoseSpace space) {
  Eigen::Matrix3d M_b = chain_basis(chain, space);
  std::vector<Eigen::Vector3d> angles;
  angles.reserve(chain.vectors.size());
  for (const PoseVector& vector : chain.vectors)
    angles.push_back(direction_angles(to_local(M_b, vector.coords)));
  return angles;
}

void append_frame_angles(const MotionFrame& frame, PoseSpace space,
                         std::vector<Eigen::Vector3d>& out) {
  for (const VectorChain& chain : frame.chains) {
    std::vector<Eigen::Vector3d> angles = chain_angles(chain, space);
    out.insert(out.end(), angles.begin(), angles.end());
  }
}

double chain_differential(const VectorChain& a, const VectorChain& b, PoseSpace space) {
  return rms_differential(chain_angles(a, space), chain_angles(b, space));
}

std::vector<Eigen::Vector3d> chain_angles_in_parent_frames(const VectorChain& chain) {
  std::vector<Eigen::Vector3d> angles;
  if (chain.vectors.empty()) return angles;
  angles.push_back(direction_angles(chain.vectors.front().coords));
  Eigen::Matrix3d F = chain.R_WR ? *chain.R_WR : root_vector_basis(chain.vectors.front().coords);
  for (std::size_t i = 1; i < chain.vectors.size(); ++i) {
    const Eigen::Vector3d& parent = chain.vectors[i - 1].coords;
    const Eigen::Vector3d& child = chain.vectors[i].coords;
    angles.push_back(direction_angles(to_local(F, child)));
    F = Eigen::Quaterniond::FromTwoVectors(parent, child).toRotationMatrix() * F;
  }
  return angles;
}

}  // namespace sinew
