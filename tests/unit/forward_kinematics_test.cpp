#include <catch2/catch.hpp>

#include <cmath>

#include "lib/core/error.h"
#include "lib/rig/forward_kinematics.h"

using namespace sinew;

namespace {

const double kPi = std::acos(-1.0);

Eigen::Isometry3d pose(const Eigen::Vector3d& p,
                       const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

JointAxis rotation(const std::string& name, const Eigen::Vector3d& axis_J) {
  JointAxis axis;
  axis.name = name;
  axis.axis_J = axis_J;
  return axis;
}

// Base at the origin; Link at (2, 0, 0), hinged to Base at (1, 0, 0) about the joint frame's z,
// the joint frame turned 90 degrees about world x (so its z is world −y).
Rig hinge_rig() {
  Rig rig;
  rig.name = "hinge";
  rig.bodies.push_back({"Base", pose({0, 0, 0}), {}, {}, true});
  rig.bodies.push_back({"Link", pose({2, 0, 0}), {}, {}, false});
  Joint joint;
  joint.name = "Hinge";
  joint.parent = "Base";
  joint.child = "Link";
  joint.X_WJ =
      pose({1, 0, 0}, Eigen::Matrix3d(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX())));
  joint.axes.push_back(rotation("flexion", Eigen::Vector3d::UnitZ()));
  rig.joints.push_back(joint);
  return rig;
}

}  // namespace

TEST_CASE("forward kinematics turns a child about its joint frame's axis") {
  Rig rig = hinge_rig();
  RigPose rest = forward_kinematics(rig, rest_coordinates(rig));
  CHECK(rest.X_WB[1].isApprox(rig.bodies[1].X_WB, 1e-15));
  CHECK(rest.X_WJ[0].isApprox(rig.joints[0].X_WJ, 1e-15));
  // +90 degrees about world −y takes the Link's offset (1, 0, 0) from the joint to (0, 0, 1).
  RigPose bent = forward_kinematics(rig, {{kPi / 2}});
  CHECK(bent.X_WB[1].translation().isApprox(Eigen::Vector3d(1, 0, 1), 1e-15));
  CHECK(bent.X_WB[1].linear().isApprox(
      Eigen::Matrix3d(Eigen::AngleAxisd(kPi / 2, -Eigen::Vector3d::UnitY())), 1e-15));
  CHECK(bent.X_WJ[0].translation().isApprox(Eigen::Vector3d(1, 0, 0), 1e-15));
  // The root's animation carries everything with it.
  Eigen::Isometry3d X_W_root =
      pose({0, 5, 0}, Eigen::Matrix3d(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ())));
  RigPose moved = forward_kinematics(rig, {{kPi / 2}}, X_W_root);
  CHECK(moved.X_WB[1].isApprox(X_W_root * bent.X_WB[1], 1e-14));
}

TEST_CASE("a joint's axes compose parent side first, so later axes turn with earlier ones") {
  Rig rig = hinge_rig();
  rig.joints[0].X_WJ = pose({1, 0, 0});
  rig.joints[0].axes = {rotation("abduction", Eigen::Vector3d::UnitY()),
                        rotation("flexion", Eigen::Vector3d::UnitZ())};
  // Abduct 90 degrees about y: the Link's offset (1, 0, 0) goes to −z and the flexion axis z
  // to world x; flexing 90 degrees about world x then takes the offset from −z to +y.
  RigPose both = forward_kinematics(rig, {{kPi / 2, kPi / 2}});
  CHECK(both.X_WB[1].translation().isApprox(Eigen::Vector3d(1, 1, 0), 1e-15));
  // Abduction alone takes it to (1, 0, −1), where the other composition (Rz·Ry) would leave it.
  CHECK(forward_kinematics(rig, {{kPi / 2, 0}})
            .X_WB[1]
            .translation()
            .isApprox(Eigen::Vector3d(1, 0, -1), 1e-15));
  Eigen::Matrix3d expected = Eigen::Matrix3d(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY())) *
                             Eigen::Matrix3d(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  CHECK(both.X_WB[1].linear().isApprox(expected, 1e-15));
}

TEST_CASE("translation axes slide the child along the joint frame's axis") {
  Rig rig = hinge_rig();
  rig.joints[0].axes = {rotation("slide", Eigen::Vector3d::UnitZ())};
  rig.joints[0].axes[0].kind = JointAxis::Kind::Translation;
  // The joint frame's z is world −y.
  CHECK(forward_kinematics(rig, {{0.25}})
            .X_WB[1]
            .translation()
            .isApprox(Eigen::Vector3d(2, -0.25, 0), 1e-15));
}

TEST_CASE("forward kinematics refuses coordinates of the wrong shape and joints out of order") {
  Rig rig = hinge_rig();
  CHECK_THROWS_WITH(forward_kinematics(rig, {}),
                    "rig 'hinge' has 1 joints, given coordinates for 0");
  CHECK_THROWS_WITH(forward_kinematics(rig, {{1, 2}}), "joint 'Hinge' has 1 coordinates, given 2");
  Rig reversed = rig;
  std::swap(reversed.joints[0].parent, reversed.joints[0].child);
  CHECK_THROWS_WITH(forward_kinematics(reversed, {{0}}), Catch::Contains("parents first"));
  Rig missing = rig;
  missing.joints[0].child = "Nail";
  CHECK_THROWS_WITH(forward_kinematics(missing, {{0}}), Catch::Contains("not both bodies"));
}

TEST_CASE("base joints turn the whole rig about their frames at rest, outermost first") {
  Rig rig = hinge_rig();
  // A turn about world z through (0, 1, 0), then a slide along world x of the inner one.
  Joint turn;
  turn.name = "turn";
  turn.X_WJ = pose({0, 1, 0});
  turn.axes.push_back(rotation("yaw", Eigen::Vector3d::UnitZ()));
  Joint slide;
  slide.name = "slide";
  slide.X_WJ = pose({5, 5, 5});
  JointAxis x;
  x.name = "x";
  x.kind = JointAxis::Kind::Translation;
  x.axis_J = Eigen::Vector3d::UnitX();
  slide.axes.push_back(x);
  rig.base_joints = {turn, slide};
  CHECK(root_pose(rig, rest_base_coordinates(rig)).isApprox(rig.bodies[0].X_WB, 1e-15));
  // The slide first moves the root (at the origin) to (0.5, 0, 0); the turn by 90° about z
  // through (0, 1, 0) takes that to (1, 1.5, 0), turned 90°.
  Eigen::Isometry3d X = root_pose(rig, {{kPi / 2}, {0.5}});
  CHECK(X.translation().isApprox(Eigen::Vector3d(1, 1.5, 0), 1e-15));
  CHECK(X.linear().isApprox(Eigen::Matrix3d(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ())),
                            1e-15));
  CHECK_THROWS_WITH(root_pose(rig, {{0}}),
                    "rig 'hinge' has 2 base joints, given coordinates for 1");
}

TEST_CASE("bodies' poses give the joints' moving frames, as forward kinematics does") {
  const Rig rig = hinge_rig();
  const RigPose moved = forward_kinematics(rig, {{0.7}}, pose({0.1, 0.2, 0.3}));
  const RigPose again = rig_pose_of_bodies(rig, moved.X_WB);
  CHECK(again.X_WJ[0].isApprox(moved.X_WJ[0], 1e-12));
  CHECK_THROWS_AS(rig_pose_of_bodies(rig, {pose({0, 0, 0})}), Error);
}

TEST_CASE("a rig's kinematics resolved once pose it as forward kinematics does, or part of it") {
  // Two links on the base: Link on Hinge, and Tip hinged to Link at (3, 0, 0).
  Rig rig = hinge_rig();
  rig.bodies.push_back({"Tip", pose({4, 0, 0}), {}, {}, false});
  Joint tip = rig.joints[0];
  tip.name = "TipHinge";
  tip.parent = "Link";
  tip.child = "Tip";
  tip.X_WJ.translation() = Eigen::Vector3d(3, 0, 0);
  rig.joints.push_back(tip);
  const JointCoordinates q = {{0.3}, {-0.7}};
  const Eigen::Isometry3d X_W_root = pose({0, 1, 2});
  const RigPose whole = forward_kinematics(rig, q, X_W_root);
  const RigKinematics kinematics(rig);
  std::vector<Eigen::Isometry3d> X_WB, X_WJ;
  kinematics.pose(q, X_W_root, X_WB, &X_WJ);
  for (std::size_t b = 0; b < X_WB.size(); ++b) CHECK(X_WB[b].matrix() == whole.X_WB[b].matrix());
  for (std::size_t j = 0; j < X_WJ.size(); ++j) CHECK(X_WJ[j].matrix() == whole.X_WJ[j].matrix());
  // The joints to Link alone place Link, and leave Tip as it was.
  const std::vector<bool> to_link = kinematics.joints_to({1});
  CHECK(to_link == std::vector<bool>{true, false});
  CHECK(kinematics.joints_to({2}) == std::vector<bool>{true, true});
  std::vector<Eigen::Isometry3d> part(3, pose({9, 9, 9}));
  kinematics.pose(q, X_W_root, part, nullptr, &to_link);
  CHECK(part[1].matrix() == whole.X_WB[1].matrix());
  CHECK(part[2].translation() == Eigen::Vector3d(9, 9, 9));
  // Moved from another pose, only what changed is placed again: the same poses, bit for bit.
  std::vector<Eigen::Isometry3d> moved;
  const JointCoordinates before = {{0.3}, {0.2}};
  kinematics.pose(before, X_W_root, moved);
  kinematics.update(q, before, X_W_root, false, moved);
  for (std::size_t b = 0; b < moved.size(); ++b) CHECK(moved[b].matrix() == whole.X_WB[b].matrix());
  const Eigen::Isometry3d elsewhere = pose({1, 1, 1});
  kinematics.update(q, q, elsewhere, true, moved);
  const RigPose carried = forward_kinematics(rig, q, elsewhere);
  for (std::size_t b = 0; b < moved.size(); ++b)
    CHECK(moved[b].matrix() == carried.X_WB[b].matrix());
  CHECK_THROWS_WITH(kinematics.pose({{0}}, X_W_root, X_WB),
                    "rig 'hinge' has 2 joints, given coordinates for 1");
}
