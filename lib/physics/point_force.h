#pragma once
// A force on a body at a point: what the muscle models produce and the physics world applies.

#include <Eigen/Core>

namespace sinew {

struct PointForce {
  int body = 0;             // Rig::bodies index
  Eigen::Vector3d force_W;  // N, in W
  Eigen::Vector3d p_W;      // point of application, m, in W
};

}  // namespace sinew
