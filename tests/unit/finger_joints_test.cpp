#include <catch2/catch.hpp>

#include "lib/rig/finger_joints.h"

using namespace sinew;
using Catch::Matchers::WithinAbs;

TEST_CASE("a finger joint's role comes from its name, else its depth") {
  CHECK(finger_joint_from_name("MCPJnt") == FingerJoint::MCP);
  CHECK(finger_joint_from_name("index_pip") == FingerJoint::PIP);
  CHECK(finger_joint_from_name("Dip2") == FingerJoint::DIP);
  CHECK(finger_joint_from_name("WristJnt") == FingerJoint::None);
  CHECK(finger_joint_from_depth(1) == FingerJoint::MCP);
  CHECK(finger_joint_from_depth(2) == FingerJoint::PIP);
  CHECK(finger_joint_from_depth(3) == FingerJoint::DIP);
  CHECK(finger_joint_from_depth(0) == FingerJoint::None);
  CHECK(finger_joint_from_depth(4) == FingerJoint::None);
}

TEST_CASE("eq. 4.1-4.4: the anatomical ranges, in radians") {
  CHECK(mcp_flexion_range().lower == 0);
  CHECK_THAT(mcp_flexion_range().upper, WithinAbs(1.5707963267948966, 1e-15));     // 90°
  CHECK_THAT(pip_flexion_range().upper, WithinAbs(1.9198621771937625, 1e-15));     // 110°
  CHECK_THAT(dip_flexion_range().upper, WithinAbs(1.5707963267948966, 1e-15));     // 90°
  CHECK_THAT(mcp_abduction_range().lower, WithinAbs(-0.2617993877991494, 1e-15));  // −15°
  CHECK_THAT(mcp_abduction_range().upper, WithinAbs(0.2617993877991494, 1e-15));
  CHECK(anatomical_range(FingerJoint::PIP, "flexion")->upper == pip_flexion_range().upper);
  CHECK(anatomical_range(FingerJoint::MCP, "abduction")->lower == mcp_abduction_range().lower);
  CHECK_FALSE(anatomical_range(FingerJoint::PIP, "abduction"));
  CHECK_FALSE(anatomical_range(FingerJoint::MCP, "twist"));
  CHECK_FALSE(anatomical_range(FingerJoint::None, "flexion"));
}

TEST_CASE("eq. 4.7: the DIP flexes two thirds as far as the PIP") {
  CHECK_THAT(dip_per_pip_flexion() * 0.9, WithinAbs(0.6, 1e-15));
}
