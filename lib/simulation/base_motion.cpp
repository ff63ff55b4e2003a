#include "lib/simulation/base_motion.h"

#include "lib/core/enum_names.h"
#include "lib/core/error.h"
#include "lib/motion/rig_motion.h"

namespace sinew {
namespace {

const EnumName<BaseReference> kBaseReferences[] = {{BaseReference::FirstFrame, "first-frame"},
                                                   {BaseReference::RigRest, "rig-rest"},
                                                   {BaseReference::Fixed, "fixed"}};

// X_WR of the first chain of `frame`: its root frame (identity when unknown) at its start.
Eigen::Isometry3d root_pose(const MotionFrame& frame) {
  const VectorChain& chain = frame.chains.front();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (chain.R_WR) X.linear() = *chain.R_WR;
  X.translation() = chain.vectors.empty() ? chain.endnode : chain.vectors.front().pos;
  return X;
}

}  // namespace

std::vector<Eigen::Isometry3d> replay_base_poses(const Rig& rig, const Motion& motion,
                                                 BaseReference reference) {
  if (rig.bodies.empty() || !rig.bodies.front().kinematic || reference == BaseReference::Fixed)
    return {};
  return base_poses_from_motion(rig, motion, reference);
}

std::vector<Eigen::Isometry3d> base_poses_from_motion(const Rig& rig, const Motion& motion,
                                                      BaseReference reference) {
  if (rig.bodies.empty() || !rig.bodies.front().kinematic) {
    throw Error("the rig's root is not kinematic: a motion cannot move its base");
  }
  if (motion.frames.empty() || motion.frames.front().chains.empty())
    throw Error("the motion has no frames or no chains");
  Eigen::Isometry3d X_WR0 = root_pose(motion.frames.front());
  if (reference == BaseReference::RigRest) {
    // The rig's first chain at rest (the motion's first chain, which moves the base): its
    // first joint's origin, in the frame of the body its first vector lies on (the joint's
    // child), as mocap-to-vectors writes a rig's chain.
    const Joint& first = *rig.find_joint(
        end_effector_chains(rig).front().front());  // an Error without an end effector
    X_WR0 = Eigen::Isometry3d::Identity();
    if (motion.frames.front().chains.front().R_WR)
      X_WR0.linear() = rig.find_body(first.child)->X_WB.linear();
    X_WR0.translation() = first.X_WJ.translation();
  }
  const Eigen::Isometry3d X_WR0_inverse = X_WR0.inverse();
  std::vector<Eigen::Isometry3d> poses;
  for (const MotionFrame& frame : motion.frames) {
    if (frame.chains.empty())
      throw Error("frame " + std::to_string(frame.number) + " of the motion has no chains");
    poses.push_back(root_pose(frame) * X_WR0_inverse * rig.bodies.front().X_WB);
  }
  return poses;
}

std::string base_reference_name(BaseReference reference) {
  return enum_name(kBaseReferences, reference);
}

bool parse_base_reference(const std::string& text, BaseReference& reference) {
  return parse_enum_name(kBaseReferences, text, reference);
}

std::vector<std::string> base_reference_names() { return enum_names(kBaseReferences); }

}  // namespace sinew
