#include "lib/motion/skeleton_clip.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/motion/frame_limit.h"

namespace sinew {

int SkeletonClip::find_joint(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::string SkeletonClip::joint_names() const {
  std::string names;
  for (const SkeletonJoint& joint : joints) {
    if (joint.end_site) continue;
    if (!names.empty()) names += ", ";
    names += joint.name;
  }
  return names;
}

std::vector<Eigen::Affine3d> world_transforms(const SkeletonClip& clip, std::size_t frame) {
  return world_transforms(clip, clip.frames.at(frame));
}

std::vector<Eigen::Affine3d> world_transforms(const SkeletonClip& clip,
                                              const std::vector<JointPose>& poses) {
  std::vector<Eigen::Affine3d> X_WJ(clip.joints.size());
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const JointPose& pose = poses[j];
    Eigen::Affine3d X_PJ =
        Eigen::Translation3d(pose.translation) * pose.rotation * Eigen::Scaling(pose.scale);
    int parent = clip.joints[j].parent;
    X_WJ[j] = parent < 0 ? X_PJ : X_WJ[parent] * X_PJ;
  }
  return X_WJ;
}

std::vector<Eigen::Matrix3d> rest_orientations(const SkeletonClip& clip) {
  std::vector<Eigen::Matrix3d> R_WJ(clip.joints.size(), Eigen::Matrix3d::Identity());
  if (clip.rest.empty()) return R_WJ;
  const std::vector<Eigen::Affine3d> X_WJ = world_transforms(clip, clip.rest);
  for (std::size_t j = 0; j < clip.joints.size(); ++j) R_WJ[j] = X_WJ[j].rotation();
  return R_WJ;
}

JointPose interpolate(const JointPose& a, const JointPose& b, double t) {
  JointPose pose;
  pose.translation = (1 - t) * a.translation + t * b.translation;
  pose.rotation = a.rotation.slerp(t, b.rotation);
  pose.scale = (1 - t) * a.scale + t * b.scale;
  return pose;
}

SkeletonClip resample(const SkeletonClip& clip, double frame_time) {
  if (!(frame_time > 0)) throw Error("resampling needs a positive frame time");
  if (clip.frames.empty()) throw Error({clip.source, 0}, "no frames to resample");
  SkeletonClip out = clip;
  out.frame_time = frame_time;
  out.frames.clear();
  const std::size_t last = clip.frames.size() - 1;
  const double duration = static_cast<double>(last) * clip.frame_time;
  // The 1e-9 keeps a last frame that lands on the clip's end despite rounding.
  const double frames = std::floor(duration / frame_time + 1e-9) + 1;
  check_frame_count(frames, duration, 1 / frame_time, {clip.source, 0});
  const auto count = static_cast<std::size_t>(frames);
  for (std::size_t k = 0; k < count; ++k) {
    double u =
        std::min(static_cast<double>(k) * frame_time / clip.frame_time, static_cast<double>(last));
    auto i = std::min(static_cast<std::size_t>(std::floor(u)), last);
    double t = u - static_cast<double>(i);
    if (i == last) {
      out.frames.push_back(clip.frames[last]);
      continue;
    }
    std::vector<JointPose> poses(clip.joints.size());
    for (std::size_t j = 0; j < clip.joints.size(); ++j)
      poses[j] = interpolate(clip.frames[i][j], clip.frames[i + 1][j], t);
    out.frames.push_back(std::move(poses));
  }
  return out;
}

}  // namespace sinew
