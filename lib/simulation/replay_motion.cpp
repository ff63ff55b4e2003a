#include "lib/simulation/replay_motion.h"

#include "lib/motion/rig_motion.h"
#include "lib/rig/forward_kinematics.h"

namespace sinew {
namespace {

Eigen::Isometry3d translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

}  // namespace

Motion replay_vectors(const Rig& rig, const Replay& replay,
                      const std::vector<std::vector<std::string>>& chains,
                      const std::string& source) {
  std::vector<RigPose> poses;
  for (const std::vector<Eigen::Isometry3d>& X_WB : replay.X_WB)
    poses.push_back(rig_pose_of_bodies(rig, X_WB));
  return rig_poses_to_vectors(rig, poses, 1 / replay.frame_rate, chains, source);
}

SkeletonClip replay_skeleton(const Rig& rig, const Replay& replay, double units_per_metre) {
  SkeletonClip clip;
  clip.source = "the replay of " + rig.name;
  clip.frame_time = 1 / replay.frame_rate;
  // Per skeleton joint: the body carrying it and its frame N in that body at rest, X_BN
  // (world axes, origin at the joint).
  std::vector<int> body_of;
  std::vector<Eigen::Isometry3d> X_BN;
  std::vector<int> node_of_body(rig.bodies.size(), -1);  // the joint a body's children hang from
  clip.joints.push_back({rig.bodies.front().name, -1, false});
  body_of.push_back(0);
  X_BN.push_back(rig.bodies.front().X_WB.inverse() *
                 translation(rig.bodies.front().X_WB.translation()));
  node_of_body[0] = 0;
  for (const Joint& joint : rig.joints) {
    const int parent = rig.body_index(joint.parent), child = rig.body_index(joint.child);
    clip.joints.push_back({joint.name, node_of_body[parent], false});
    body_of.push_back(child);
    X_BN.push_back(rig.bodies[child].X_WB.inverse() * translation(joint.X_WJ.translation()));
    node_of_body[child] = static_cast<int>(clip.joints.size()) - 1;
  }
  const std::size_t end_sites = clip.joints.size();  // the end effectors' End Sites follow
  for (const EndEffector& end : rig.end_effectors) {
    const int body = rig.body_index(end.body);
    clip.joints.push_back(
        {clip.joints[node_of_body[body]].name + " End Site", node_of_body[body], true});
    body_of.push_back(body);
    X_BN.push_back(translation(end.p_BE_B));
  }
  for (const std::vector<Eigen::Isometry3d>& X_WB : replay.X_WB) {
    std::vector<Eigen::Isometry3d> X_WN;
    for (std::size_t n = 0; n < clip.joints.size(); ++n) X_WN.push_back(X_WB[body_of[n]] * X_BN[n]);
    std::vector<JointPose> frame;
    for (std::size_t n = 0; n < clip.joints.size(); ++n) {
      const int parent = clip.joints[n].parent;
      const Eigen::Isometry3d X_PN = parent < 0 ? X_WN[n] : X_WN[parent].inverse() * X_WN[n];
      JointPose pose;
      pose.translation = units_per_metre * X_PN.translation();
      // An End Site does not turn; it is where the tip is.
      pose.rotation =
          n >= end_sites ? Eigen::Quaterniond::Identity() : Eigen::Quaterniond(X_PN.linear());
      frame.push_back(pose);
    }
    clip.frames.push_back(std::move(frame));
  }
  return clip;
}

}  // namespace sinew
