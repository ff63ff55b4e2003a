#include "lib/motion/skeleton_joints.h"

#include <set>

#include "lib/core/error.h"

namespace sinew {
namespace {

// The skeleton at rest: SkeletonClip::rest, or where it has none every joint at its frame-0
// translation, unturned (as root frames are measured, skeleton_clip.h).
std::vector<JointPose> rest_poses(const SkeletonClip& clip) {
  if (!clip.rest.empty()) return clip.rest;
  if (clip.frames.empty())
    throw Error({clip.source, 0}, "the skeleton has neither a rest pose nor a frame");
  std::vector<JointPose> poses;
  for (const JointPose& pose : clip.frames.front())
    poses.push_back({pose.translation, Eigen::Quaterniond::Identity(), pose.scale});
  return poses;
}

Eigen::Vector3d unit_axis(int axis) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[std::abs(axis) - 1] = axis > 0 ? 1 : -1;
  return v;
}

// X_WJ as a Maya matrix (rows: J's x, y, z axes in W, then its origin), J's z the skeleton
// joint's flexion axis and its y the abduction axis.
MayaMatrix joint_frame(const Eigen::Affine3d& X_WS, const SkeletonJointOptions& options) {
  const Eigen::Matrix3d R_WS = X_WS.rotation();  // without the joint's scale
  const Eigen::Vector3d z = R_WS * unit_axis(options.flexion_axis);
  const Eigen::Vector3d y = R_WS * unit_axis(options.abduction_axis);
  const Eigen::Vector3d x = y.cross(z);
  const Eigen::Vector3d origin = X_WS.translation();
  MayaMatrix m{};
  for (int i = 0; i < 3; ++i) {
    m[static_cast<std::size_t>(i)] = x[i];
    m[static_cast<std::size_t>(4 + i)] = y[i];
    m[static_cast<std::size_t>(8 + i)] = z[i];
    m[static_cast<std::size_t>(12 + i)] = origin[i];
  }
  m[15] = 1;
  return m;
}

}  // namespace

SkeletonRigRecords skeleton_rig_records(const SkeletonClip& clip,
                                        const std::vector<std::string>& hull_names,
                                        const SkeletonJointOptions& options) {
  const SourceLocation source{clip.source, 0};
  if (std::abs(options.flexion_axis) == std::abs(options.abduction_axis) ||
      std::abs(options.flexion_axis) < 1 || std::abs(options.flexion_axis) > 3 ||
      std::abs(options.abduction_axis) < 1 || std::abs(options.abduction_axis) > 3)
    throw Error("the flexion and abduction axes must be two different axes of x, y, z");
  const std::set<std::string> hulls(hull_names.begin(), hull_names.end());
  const std::vector<Eigen::Affine3d> X_WS = world_transforms(clip, rest_poses(clip));
  // body_of[j]: the nearest of joint j and its ancestors that names a hull; body_above[j]: the
  // nearest of its ancestors alone (−1: none).
  std::vector<int> body_of(clip.joints.size(), -1), body_above(clip.joints.size(), -1);
  const auto name = [&](int j) { return clip.joints[static_cast<std::size_t>(j)].name; };
  SkeletonRigRecords records;
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const SkeletonJoint& joint = clip.joints[j];
    const int above = joint.parent < 0 ? -1 : body_of[static_cast<std::size_t>(joint.parent)];
    const bool body = !joint.end_site && hulls.count(joint.name) > 0;
    body_of[j] = body ? static_cast<int>(j) : above;
    body_above[j] = above;
    if (!body) continue;
    if (above < 0) {
      records.roots.push_back(joint.name);
      continue;
    }
    JointRecord record;
    record.name = joint.name;
    record.type = options.type;
    record.actor1 = name(above);
    record.actor2 = joint.name;
    record.matrix = joint_frame(X_WS[j], options);
    record.source = record.actor1_source = record.actor2_source = source;
    records.joints.push_back(record);
  }
  if (options.tip.empty()) return records;

  const int tip = clip.find_joint(options.tip);
  if (tip < 0)
    throw Error(source, "--end-effector: the skeleton has no joint '" + options.tip + "'");
  const int body = body_of[static_cast<std::size_t>(tip)];
  if (body < 0)
    throw Error(source,
                "--end-effector: no joint from '" + options.tip + "' to the root names a hull");
  // The chain starts at the first joint below the tip's root body: up the bodies to it.
  std::string chain_start;
  for (int b = body; body_above[static_cast<std::size_t>(b)] >= 0;
       b = body_above[static_cast<std::size_t>(b)])
    chain_start = name(b);
  if (chain_start.empty())
    throw Error(source,
                "--end-effector: '" + options.tip + "' lies on a root body: no joint leads to it");
  EndEffectorRecord end;
  end.name = options.tip;
  end.link_joint = chain_start;
  end.end_body = name(body);
  Eigen::Affine3d X_WE = Eigen::Affine3d::Identity();
  X_WE.translation() = X_WS[static_cast<std::size_t>(tip)].translation();
  end.matrix = joint_frame(X_WE, {});
  end.source = end.link_source = end.end_source = source;
  records.end_effector = end;
  return records;
}

}  // namespace sinew
