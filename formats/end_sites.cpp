#include "formats/end_sites.h"

#include <algorithm>

namespace sinew {

void add_end_site(int joint, const std::vector<Eigen::Vector3d>& bind_points,
                  std::optional<double> tip_length, const Eigen::Vector3d& fallback_direction,
                  SkeletonClip& clip, std::vector<JointPose>& rest) {
  Eigen::Vector3d direction = fallback_direction;
  double length = 0;
  if (!bind_points.empty()) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : bind_points) centroid += p;
    centroid /= static_cast<double>(bind_points.size());
    if (centroid.norm() > 0) direction = centroid.normalized();
    for (const Eigen::Vector3d& p : bind_points) length = std::max(length, p.dot(direction));
  }
  if (tip_length) length = *tip_length;
  if (!(length > 0)) return;
  const std::string name = clip.joints[static_cast<std::size_t>(joint)].name + " End Site";
  clip.joints.push_back({name, joint, true});
  JointPose tip;
  tip.translation = length * direction;
  rest.push_back(tip);
}

}  // namespace sinew
