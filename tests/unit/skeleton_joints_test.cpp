#include <catch2/catch.hpp>

#include "lib/geometry/maya_matrix.h"
#include "lib/motion/skeleton_joints.h"
#include "tests/unit/error_text.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

JointPose at(const Eigen::Vector3d& translation,
             const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity()) {
  JointPose pose;
  pose.translation = translation;
  pose.rotation = rotation;
  return pose;
}

// root → hand (turned 90° about z) → knuckle (no hull) → finger → End Site; and root → stray.
SkeletonClip finger_skeleton() {
  SkeletonClip clip;
  clip.source = "hand.glb";
  clip.joints = {
      {"root", -1}, {"hand", 0}, {"knuckle", 1}, {"finger", 2}, {"finger End Site", 3, true},
      {"stray", 0}};
  const Eigen::Quaterniond quarter(Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()));
  clip.rest = {at({0, 0, 0}), at({1, 0, 0}, quarter), at({0, 2, 0}),
               at({0, 3, 0}), at({0, 1, 0}),          at({0, 0, 5})};
  clip.frames = {clip.rest};
  return clip;
}

}  // namespace

TEST_CASE("a skeleton's joints that name hulls become bodies joined at their rest place") {
  const SkeletonClip clip = finger_skeleton();
  SkeletonJointOptions options;
  options.tip = "finger End Site";
  const SkeletonRigRecords records =
      skeleton_rig_records(clip, {"root", "hand", "finger"}, options);
  REQUIRE(records.roots == std::vector<std::string>{"root"});
  REQUIRE(records.joints.size() == 2);
  const JointRecord& hand = records.joints[0];
  CHECK(hand.name == "hand");
  CHECK(hand.actor1 == "root");
  CHECK(hand.actor2 == "hand");
  CHECK(hand.type == JointType::Spherical);
  // The knuckle has no hull: the finger hangs from the hand, at its own rest place. The hand
  // is turned 90° about z, so the knuckle's (0, 2, 0) is world (−2, 0, 0) from the hand.
  const JointRecord& finger = records.joints[1];
  CHECK(finger.actor1 == "hand");
  CHECK(finger.actor2 == "finger");
  const Eigen::Isometry3d X_WJ = isometry_from_maya(finger.matrix);
  CHECK(X_WJ.translation().isApprox(Eigen::Vector3d(-4, 0, 0)));
  // Flexion about the skeleton joint's z, abduction about its y (the thesis's axes).
  CHECK(X_WJ.linear().col(2).isApprox(Eigen::Vector3d::UnitZ()));
  CHECK(X_WJ.linear().col(1).isApprox(-Eigen::Vector3d::UnitX()));
  // The End Site is the end effector, on the finger; its chain starts below the root.
  REQUIRE(records.end_effector);
  CHECK(records.end_effector->end_body == "finger");
  CHECK(records.end_effector->link_joint == "hand");
  CHECK(maya_translation(records.end_effector->matrix).isApprox(Eigen::Vector3d(-5, 0, 0)));
}

TEST_CASE("a skeleton joint's axes map onto sinew's flexion and abduction axes") {
  SkeletonJointOptions options;
  options.flexion_axis = -1;   // the joint's −x flexes
  options.abduction_axis = 3;  // its z abducts
  const SkeletonRigRecords records =
      skeleton_rig_records(finger_skeleton(), {"root", "stray"}, options);
  REQUIRE(records.joints.size() == 1);
  const Eigen::Matrix3d R_WJ = isometry_from_maya(records.joints[0].matrix).linear();
  CHECK(R_WJ.col(2).isApprox(-Eigen::Vector3d::UnitX()));
  CHECK(R_WJ.col(1).isApprox(Eigen::Vector3d::UnitZ()));
  CHECK(R_WJ.determinant() == Approx(1));
}

TEST_CASE("skeleton rig records refuse what they cannot place") {
  const SkeletonClip clip = finger_skeleton();
  SkeletonJointOptions options;
  options.tip = "nail";
  CHECK(error_text([&] { skeleton_rig_records(clip, {"root"}, options); }) ==
        "hand.glb: --end-effector: the skeleton has no joint 'nail'");
  options.tip = "root";
  CHECK(error_text([&] { skeleton_rig_records(clip, {"root"}, options); }) ==
        "hand.glb: --end-effector: 'root' lies on a root body: no joint leads to it");
  options.tip = "finger";
  CHECK(error_text([&] { skeleton_rig_records(clip, {"stray"}, options); }) ==
        "hand.glb: --end-effector: no joint from 'finger' to the root names a hull");
  options.tip.clear();
  options.abduction_axis = -3;
  CHECK(error_text([&] { skeleton_rig_records(clip, {"root"}, options); }) ==
        "the flexion and abduction axes must be two different axes of x, y, z");
  // Two bodies that no joint above joins are two roots, for the caller to choose from.
  options.abduction_axis = 2;
  CHECK(skeleton_rig_records(clip, {"hand", "stray"}, options).roots ==
        std::vector<std::string>{"hand", "stray"});
}
