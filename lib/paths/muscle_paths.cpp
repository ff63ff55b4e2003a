#include "lib/paths/muscle_paths.h"

#include <cmath>

namespace sinew {

std::optional<JointWrap> joint_wrap(const Rig& rig, const Joint& joint, int parent,
                                    const Eigen::Vector3d& p_parent_B, int child,
                                    const Eigen::Vector3d& p_child_B) {
  const Eigen::Isometry3d& X_WP = rig.bodies[parent].X_WB;
  const Eigen::Isometry3d& X_WC = rig.bodies[child].X_WB;
  const Eigen::Vector3d a_W = X_WP * p_parent_B, b_W = X_WC * p_child_B;
  const Eigen::Vector3d O_W = joint.X_WJ.translation();
  // The candidate axes at the rest pose, each with the body it turns with.
  std::vector<std::pair<int, Eigen::Vector3d>> candidates;
  const std::vector<JointAxis>& axes = joint.axes;
  if (!axes.empty() && axes.front().kind == JointAxis::Kind::Rotation) {
    candidates.push_back({parent, joint.X_WJ.linear() * axes.front().axis_J});
  }
  if (axes.size() > 1 && axes.back().kind == JointAxis::Kind::Rotation) {
    candidates.push_back({child, joint.X_WJ.linear() * axes.back().axis_J});
  }
  std::optional<JointWrap> best;
  for (const auto& [body, u_W] : candidates) {
    const Eigen::Vector3d u = u_W.normalized();
    const double m = signed_axis_distance(a_W, b_W, O_W, u);
    if (best && std::abs(m) <= best->radius) continue;
    // The segment must pass over the joint: the point of its line nearest the axis lies
    // between its ends, and it keeps some distance from the axis (else it has no side).
    const Eigen::Vector3d a = a_W - O_W - (a_W - O_W).dot(u) * u,
                          d = (b_W - a_W) - (b_W - a_W).dot(u) * u;
    const double foot = -a.dot(d) / d.squaredNorm();
    if (!(std::abs(m) > 1e-6 * d.norm()) || !(foot > 0 && foot < 1)) continue;
    const Eigen::Isometry3d X_BW = rig.bodies[body].X_WB.inverse();
    JointWrap wrap;
    wrap.frame_body = body;
    wrap.p_O = X_BW * O_W;
    wrap.u = X_BW.linear() * u;
    wrap.radius = std::abs(m);
    wrap.side = m > 0 ? 1 : -1;
    wrap.toward_side = X_BW.linear() * (a + foot * d).normalized();
    best = wrap;
  }
  return best;
}

MusclePaths muscle_paths(const Rig& rig) {
  MusclePaths paths;
  paths.muscle_count = static_cast<int>(rig.muscles.size());
  for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
    const Muscle& muscle = rig.muscles[m];
    if (muscle.strands.empty()) throw Error("muscle " + muscle.name + " has no strands");
    for (const std::vector<MuscleLocator>& strand : muscle.strands) {
      if (strand.size() < 2) {
        throw Error("muscle " + muscle.name + " has a strand of " + std::to_string(strand.size()) +
                    " locator(s): a tendon path needs an origin and an insertion");
      }
      TendonPath path;
      path.muscle = static_cast<int>(m);
      path.strand_count = static_cast<int>(muscle.strands.size());
      for (const MuscleLocator& locator : strand) {
        const int body = rig.body_index(locator.body);
        if (body < 0)
          throw Error("muscle " + muscle.name + ": a locator lies on body " + locator.body +
                      ", which the rig lacks");
        path.points.push_back({body, rig.bodies[body].kinematic, locator.tendon_point_B(),
                               locator.normal_B.normalized()});
        const std::size_t k = path.points.size() - 1;
        if (k == 0 || path.points[k - 1].body == body) continue;
        TendonCrossing crossing;
        crossing.k = static_cast<int>(k);
        const TendonPoint& before = path.points[k - 1];
        const TendonPoint& after = path.points[k];
        const Joint* into_after = rig.joint_to(rig.bodies[after.body].name);
        const Joint* into_before = rig.joint_to(rig.bodies[before.body].name);
        if (into_after && rig.body_index(into_after->parent) == before.body) {
          crossing.wrap =
              joint_wrap(rig, *into_after, before.body, before.p_BT_B, after.body, after.p_BT_B);
        } else if (into_before && rig.body_index(into_before->parent) == after.body) {
          crossing.parent_first = false;
          crossing.wrap =
              joint_wrap(rig, *into_before, after.body, after.p_BT_B, before.body, before.p_BT_B);
        }
        path.crossings.push_back(crossing);
      }
      paths.strands.push_back(std::move(path));
    }
  }
  return paths;
}

}  // namespace sinew
