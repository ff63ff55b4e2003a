#include "lib/paths/side_sites.h"

#include <algorithm>
#include <cmath>

#include "lib/rig/forward_kinematics.h"

namespace sinew {
namespace {

// Per pose: 0 straight, 1 the short way round, 2 the long way.
enum Way { Straight, ShortWay, LongWay };

// The poses of `joint` sampled (see side_sites.h): every combination of its rotations' angles.
std::vector<std::vector<double>> sampled_poses(const Joint& joint) {
  const int per_axis = joint.axes.size() > 1 ? 7 : 13;
  std::vector<std::vector<double>> poses{std::vector<double>(joint.axes.size(), 0.0)};
  for (std::size_t i = 0; i < joint.axes.size(); ++i) {
    const JointAxis& axis = joint.axes[i];
    if (axis.kind != JointAxis::Kind::Rotation) continue;
    const double lower = axis.limited ? axis.lower : -M_PI / 2;
    const double upper = axis.limited ? axis.upper : M_PI / 2;
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& q : poses) {
      for (int k = 0; k < per_axis; ++k) {
        next.push_back(q);
        next.back()[i] = lower + (upper - lower) * k / (per_axis - 1);
      }
    }
    poses = std::move(next);
  }
  return poses;
}

// The side direction for `wrap` (in its frame body F): the segment's end on F at `fixed_F`, its
// other end at each of `others_F` (one per sampled pose).
Eigen::Vector3d side_direction(const JointWrap& wrap, const Eigen::Vector3d& fixed_F,
                               const std::vector<Eigen::Vector3d>& others_F) {
  const double radius = mujoco_cylinder_radius(wrap);
  auto ways = [&](const Eigen::Vector3d& side) {
    std::vector<Way> way;
    for (const Eigen::Vector3d& other : others_F) {
      const std::optional<WrapTangents> t =
          wrap_tangents(fixed_F, other, wrap.p_O, wrap.u, radius, side);
      way.push_back(!t ? Straight : t->arc > M_PI * radius ? LongWay : ShortWay);
    }
    return way;
  };
  const std::vector<Way> at_rest_line = ways(wrap.toward_side);
  if (std::find(at_rest_line.begin(), at_rest_line.end(), LongWay) == at_rest_line.end())
    return wrap.toward_side;
  for (int step = 1; step <= 12; ++step) {
    for (int sign : {1, -1}) {
      const Eigen::Vector3d side =
          Eigen::AngleAxisd(sign * step * 5 * M_PI / 180, wrap.u) * wrap.toward_side;
      const std::vector<Way> way = ways(side);
      bool short_way = true;
      for (std::size_t k = 0; k < way.size(); ++k)
        short_way =
            short_way && way[k] != LongWay && (way[k] == Straight) == (at_rest_line[k] == Straight);
      if (short_way) return side;
    }
  }
  return wrap.toward_side;
}

// The side sites of every joint wrap of `paths` (muscle_paths(rig)), placed (side_sites.h).
void place_side_sites(const Rig& rig, MusclePaths& paths) {
  for (TendonPath& path : paths.strands) {
    for (TendonCrossing& crossing : path.crossings) {
      if (!crossing.wrap) continue;
      JointWrap& wrap = *crossing.wrap;
      const TendonPoint& parent = path.points[crossing.k - (crossing.parent_first ? 1 : 0)];
      const TendonPoint& child = path.points[crossing.k - (crossing.parent_first ? 0 : 1)];
      const Joint& joint = *rig.joint_to(rig.bodies[child.body].name);
      // The child in the parent's frame at the joint's coordinates q (forward_kinematics.h).
      const Eigen::Isometry3d X_PJ = rig.bodies[parent.body].X_WB.inverse() * joint.X_WJ;
      const Eigen::Isometry3d X_JC = joint.X_WJ.inverse() * rig.bodies[child.body].X_WB;
      const bool on_parent = wrap.frame_body == parent.body;
      std::vector<Eigen::Vector3d> others_F;
      for (const std::vector<double>& q : sampled_poses(joint)) {
        const Eigen::Isometry3d X_PC = X_PJ * joint_motion(joint, q) * X_JC;
        others_F.push_back(on_parent ? X_PC * child.p_BT_B : X_PC.inverse() * parent.p_BT_B);
      }
      wrap.toward_side = side_direction(wrap, on_parent ? parent.p_BT_B : child.p_BT_B, others_F);
    }
  }
}

}  // namespace

MusclePaths wrapped_muscle_paths(const Rig& rig) {
  MusclePaths paths = muscle_paths(rig);
  place_side_sites(rig, paths);
  return paths;
}

}  // namespace sinew
