#include "lib/simulation/base_motion.h"

#include "lib/core/error.h"

namespace sinew {
namespace {

// X_WR of the first chain of `frame`: its root frame (identity when unknown) at its start.
Eigen::Isometry3d root_pose(const MotionFrame& frame) {
  const VectorChain& chain = frame.chains.front();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (chain.R_WR) X.linear() = *chain.R_WR;
  X.translation() = chain.vectors.empty() ? chain.endnode : chain.vectors.front().pos;
  return X;
}

}  // namespace

std::vector<Eigen::Isometry3d> base_poses_from_motion(const Rig& rig, const Motion& motion) {
  if (rig.bodies.empty() || !rig.bodies.front().kinematic) {
    throw Error("the rig's root is not kinematic: a motion cannot move its base");
  }
  if (motion.frames.empty() || motion.frames.front().chains.empty()) throw Error("the motion has no frames or no chains");
  const Eigen::Isometry3d X_WR0_inverse = root_pose(motion.frames.front()).inverse();
  std::vector<Eigen::Isometry3d> poses;
  for (const MotionFrame& frame : motion.frames) {
    if (frame.chains.empty()) throw Error("frame " + std::to_string(frame.number) + " of the motion has no chains");
    poses.push_back(root_pose(frame) * X_WR0_inverse * rig.bodies.front().X_WB);
  }
  return poses;
}

}  // namespace sinew
