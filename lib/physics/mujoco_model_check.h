#pragma once
// Loading an MJCF text with MuJoCo and looking at what it built: the test that rig_to_mjcf
// writes models MuJoCo accepts, and that they mean what the rig means. No MuJoCo types here.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sinew {

struct MjcfSummary {
  // What the model holds (MuJoCo's counts: bodies include the world body).
  int bodies = 0, joints = 0, tendons = 0, sites = 0, meshes = 0, equalities = 0;
  // After forward kinematics at the asked joint positions (all others 0), in the world
  // frame, metres: each joint's anchor and unit axis, each site's position, by name.
  std::map<std::string, Eigen::Vector3d> joint_anchors, joint_axes, sites_at;
  // Each tendon's length there, m.
  std::map<std::string, double> tendon_lengths;
};

// Loads `xml` through MuJoCo's virtual file system, sets the hinge and slide joints named in
// `joint_positions` (rad or m), and runs forward kinematics. MuJoCo's refusal is a
// sinew::Error carrying MuJoCo's message; so is a name that is no hinge or slide joint.
MjcfSummary inspect_mjcf(const std::string& xml,
                         const std::map<std::string, double>& joint_positions = {});

// inspect_mjcf at each of `poses` in turn, the model loaded once.
std::vector<MjcfSummary> inspect_mjcf_poses(
    const std::string& xml, const std::vector<std::map<std::string, double>>& poses);

}  // namespace sinew
