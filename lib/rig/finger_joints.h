#pragma once
// The anatomical joints of a finger (§4.2.4.2, after Lin et al. 2000): which joint of a rig
// is the MCP, PIP or DIP, their limits (eq. 4.1–4.4) and the DIP–PIP coupling (eq. 4.7).
// Angles are radians, measured from the rig's rest pose, positive in flexion (towards the
// palm) and in abduction (rotation about the joint frame's y axis).

#include <optional>
#include <string>

namespace sinew {

enum class FingerJoint { None, MCP, PIP, DIP };

// "MCP", "PIP", "DIP" or "none".
const char* finger_joint_name(FingerJoint joint);

// The first of MCP, PIP, DIP that `joint_name` contains, without regard to case ("MCPJnt",
// "index_pip"), or None.
FingerJoint finger_joint_from_name(const std::string& joint_name);

// By place along the chain: the 1st moving joint from the root is the MCP, the 2nd the PIP,
// the 3rd the DIP; any other depth is None.
FingerJoint finger_joint_from_depth(int moving_joints_from_root);

struct AngleRange {
  double lower = 0, upper = 0;  // rad
};

AngleRange mcp_flexion_range();    // eq. 4.1: 0° ≤ θ_MCP ≤ 90°
AngleRange pip_flexion_range();    // eq. 4.2: 0° ≤ θ_PIP ≤ 110°
AngleRange dip_flexion_range();    // eq. 4.3: 0° ≤ θ_DIP ≤ 90°
AngleRange mcp_abduction_range();  // eq. 4.4: −15° ≤ θ_MCP-μ ≤ 15°

// The anatomical range of axis `axis` ("flexion", "abduction") of a finger joint, or
// nullopt where eq. 4.1–4.4 set none.
std::optional<AngleRange> anatomical_range(FingerJoint joint, const std::string& axis);

// Eq. 4.7: θ_DIP = ⅔ θ_PIP; the ratio ⅔.
double dip_per_pip_flexion();

}  // namespace sinew
