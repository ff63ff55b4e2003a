#include "lib/rig/finger_joints.h"

#include <algorithm>
#include <cctype>

namespace sinew {
namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(double degrees) { return degrees * kPi / 180; }

}  // namespace

const char* finger_joint_name(FingerJoint joint) {
  switch (joint) {
    case FingerJoint::MCP:
      return "MCP";
    case FingerJoint::PIP:
      return "PIP";
    case FingerJoint::DIP:
      return "DIP";
    case FingerJoint::None:
      break;
  }
  return "none";
}

FingerJoint finger_joint_from_name(const std::string& joint_name) {
  std::string upper = joint_name;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (FingerJoint joint : {FingerJoint::MCP, FingerJoint::PIP, FingerJoint::DIP}) {
    if (upper.find(finger_joint_name(joint)) != std::string::npos) return joint;
  }
  return FingerJoint::None;
}

FingerJoint finger_joint_from_depth(int moving_joints_from_root) {
  switch (moving_joints_from_root) {
    case 1:
      return FingerJoint::MCP;
    case 2:
      return FingerJoint::PIP;
    case 3:
      return FingerJoint::DIP;
    default:
      return FingerJoint::None;
  }
}

// eq. 4.1
AngleRange mcp_flexion_range() { return {0, radians(90)}; }

// eq. 4.2
AngleRange pip_flexion_range() { return {0, radians(110)}; }

// eq. 4.3
AngleRange dip_flexion_range() { return {0, radians(90)}; }

// eq. 4.4
AngleRange mcp_abduction_range() { return {radians(-15), radians(15)}; }

std::optional<AngleRange> anatomical_range(FingerJoint joint, const std::string& axis) {
  if (axis == "flexion") {
    switch (joint) {
      case FingerJoint::MCP:
        return mcp_flexion_range();
      case FingerJoint::PIP:
        return pip_flexion_range();
      case FingerJoint::DIP:
        return dip_flexion_range();
      case FingerJoint::None:
        break;
    }
  }
  if (axis == "abduction" && joint == FingerJoint::MCP) return mcp_abduction_range();
  return std::nullopt;
}

// eq. 4.7
double dip_per_pip_flexion() { return 2.0 / 3.0; }

}  // namespace sinew
