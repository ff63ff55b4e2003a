#include "lib/rig/forward_kinematics.h"

namespace sinew {

JointCoordinates rest_coordinates(const Rig& rig) {
  JointCoordinates q;
  for (const Joint& joint : rig.joints) q.emplace_back(joint.axes.size(), 0.0);
  return q;
}

Eigen::Isometry3d joint_motion(const Joint& joint, const std::vector<double>& q) {
  if (q.size() != joint.axes.size()) {
    throw Error("joint '" + joint.name + "' has " + std::to_string(joint.axes.size()) +
                " coordinates, given " + std::to_string(q.size()));
  }
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const JointAxis& axis = joint.axes[i];
    if (axis.kind == JointAxis::Kind::Rotation) {
      M.rotate(Eigen::AngleAxisd(q[i], axis.axis_J.normalized()));
    } else {
      M.translate(q[i] * axis.axis_J.normalized());
    }
  }
  return M;
}

RigPose forward_kinematics(const Rig& rig, const JointCoordinates& q) {
  if (rig.bodies.empty()) throw Error("rig '" + rig.name + "' has no bodies");
  return forward_kinematics(rig, q, rig.bodies.front().X_WB);
}

RigPose forward_kinematics(const Rig& rig, const JointCoordinates& q,
                           const Eigen::Isometry3d& X_W_root) {
  if (rig.bodies.empty()) throw Error("rig '" + rig.name + "' has no bodies");
  if (q.size() != rig.joints.size()) {
    throw Error("rig '" + rig.name + "' has " + std::to_string(rig.joints.size()) +
                " joints, given coordinates for " + std::to_string(q.size()));
  }
  RigPose pose;
  pose.X_WB.assign(rig.bodies.size(), Eigen::Isometry3d::Identity());
  pose.X_WJ.assign(rig.joints.size(), Eigen::Isometry3d::Identity());
  std::vector<bool> placed(rig.bodies.size(), false);
  pose.X_WB[0] = X_W_root;
  placed[0] = true;
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const Joint& joint = rig.joints[j];
    int parent = rig.body_index(joint.parent), child = rig.body_index(joint.child);
    if (parent < 0 || child < 0) {
      throw Error("joint '" + joint.name + "' joins '" + joint.parent + "' and '" + joint.child +
                  "', which are not both bodies of the rig");
    }
    if (!placed[parent] || placed[child]) {
      throw Error("joint '" + joint.name +
                  "': the rig's joints do not run from the root outwards, parents first");
    }
    const Eigen::Isometry3d X_PJ = rig.bodies[parent].X_WB.inverse() * joint.X_WJ;
    const Eigen::Isometry3d X_JC = joint.X_WJ.inverse() * rig.bodies[child].X_WB;
    pose.X_WJ[j] = pose.X_WB[parent] * X_PJ * joint_motion(joint, q[j]);
    pose.X_WB[child] = pose.X_WJ[j] * X_JC;
    placed[child] = true;
  }
  return pose;
}

JointCoordinates rest_base_coordinates(const Rig& rig) {
  JointCoordinates q;
  for (const Joint& joint : rig.base_joints) q.emplace_back(joint.axes.size(), 0.0);
  return q;
}

Eigen::Isometry3d root_pose(const Rig& rig, const JointCoordinates& q_base) {
  if (rig.bodies.empty()) throw Error("rig '" + rig.name + "' has no bodies");
  if (q_base.size() != rig.base_joints.size()) {
    throw Error("rig '" + rig.name + "' has " + std::to_string(rig.base_joints.size()) +
                " base joints, given coordinates for " + std::to_string(q_base.size()));
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < rig.base_joints.size(); ++k) {
    const Joint& joint = rig.base_joints[k];
    T = T * joint.X_WJ * joint_motion(joint, q_base[k]) * joint.X_WJ.inverse();
  }
  return T * rig.bodies.front().X_WB;
}

RigPose rig_pose_of_bodies(const Rig& rig, std::vector<Eigen::Isometry3d> X_WB) {
  if (X_WB.size() != rig.bodies.size()) {
    throw Error("rig '" + rig.name + "' has " + std::to_string(rig.bodies.size()) +
                " bodies, given poses for " + std::to_string(X_WB.size()));
  }
  RigPose pose;
  pose.X_WB = std::move(X_WB);
  for (const Joint& joint : rig.joints) {
    const int child = rig.body_index(joint.child);
    if (child < 0)
      throw Error("joint '" + joint.name + "' moves '" + joint.child +
                  "', which is not a body of the rig");
    const Eigen::Isometry3d X_JC = joint.X_WJ.inverse() * rig.bodies[child].X_WB;
    pose.X_WJ.push_back(pose.X_WB[child] * X_JC.inverse());
  }
  return pose;
}

}  // namespace sinew
