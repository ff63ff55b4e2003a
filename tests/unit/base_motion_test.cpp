#include <catch2/catch.hpp>

#include "lib/core/error.h"
#include "lib/motion/rig_motion.h"
#include "lib/simulation/base_motion.h"
#include "tests/unit/test_rigs.h"

using namespace sinew;

namespace {

MotionFrame frame_at(const Eigen::Vector3d& start, const Eigen::Matrix3d& R) {
  MotionFrame frame;
  VectorChain chain;
  PoseVector vector;
  vector.pos = start;
  chain.vectors.push_back(vector);
  chain.R_WR = R;
  frame.chains.push_back(chain);
  return frame;
}

}  // namespace

TEST_CASE("the base follows the motion's root relative to its first frame") {
  const Rig rig = test::box_finger();
  const Eigen::Matrix3d turn(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  Motion motion;
  motion.frames = {frame_at({5, 6, 7}, Eigen::Matrix3d::Identity()),
                   frame_at({5, 6.5, 7}, Eigen::Matrix3d::Identity()), frame_at({5, 6, 7}, turn)};
  const std::vector<Eigen::Isometry3d> poses = base_poses_from_motion(rig, motion);
  REQUIRE(poses.size() == 3);
  const Eigen::Isometry3d& rest = rig.bodies[0].X_WB;
  CHECK(poses[0].isApprox(rest));
  CHECK(poses[1].translation().isApprox(rest.translation() + Eigen::Vector3d(0, 0.5, 0)));
  // Turned about the root's start point (5, 6, 7), not about the world's origin.
  const Eigen::Vector3d start(5, 6, 7);
  CHECK(poses[2].translation().isApprox(start + turn * (rest.translation() - start)));
  CHECK(poses[2].linear().isApprox(turn));
}

TEST_CASE("only a kinematic root follows a motion") {
  Rig rig = test::box_finger();
  CHECK_THROWS_AS(base_poses_from_motion(rig, Motion{}), Error);
  rig.bodies[0].kinematic = false;
  Motion motion;
  motion.frames = {frame_at({0, 0, 0}, Eigen::Matrix3d::Identity())};
  CHECK_THROWS_WITH(base_poses_from_motion(rig, motion), Catch::Contains("not kinematic"));
}

TEST_CASE("a capture of the rig itself places the base where the capture has it") {
  const Rig rig = test::box_finger();
  REQUIRE(rig.end_effectors.size() == 1);
  const Joint& first = *rig.find_joint(end_effector_chains(rig).front().front());
  Eigen::Isometry3d X_WJ =
      first.X_WJ;  // the chain's root frame at rest: the first vector's body's axes
  X_WJ.linear() = rig.find_body(first.child)->X_WB.linear();
  const Eigen::Isometry3d& rest = rig.bodies[0].X_WB;
  // The chain's first joint frame at rest: the base at rest, whatever the first frame says.
  const Eigen::Matrix3d turn(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  Motion motion;
  motion.frames = {frame_at(X_WJ.translation(), X_WJ.linear()),
                   frame_at(X_WJ.translation() + Eigen::Vector3d(0, 0, 1), turn * X_WJ.linear())};
  const std::vector<Eigen::Isometry3d> poses =
      base_poses_from_motion(rig, motion, BaseReference::RigRest);
  CHECK(poses[0].isApprox(rest, 1e-12));
  // Moved by 1 along z and turned about the joint's origin.
  CHECK(poses[1].translation().isApprox(X_WJ.translation() + Eigen::Vector3d(0, 0, 1) +
                                            turn * (rest.translation() - X_WJ.translation()),
                                        1e-12));
  CHECK(poses[1].linear().isApprox(turn * rest.linear(), 1e-12));
  // Relative to the first frame instead, a motion starting elsewhere still starts the base at rest.
  Motion elsewhere;
  elsewhere.frames = {frame_at({9, 9, 9}, turn)};
  CHECK(base_poses_from_motion(rig, elsewhere, BaseReference::FirstFrame)[0].isApprox(rest, 1e-12));
  CHECK_FALSE(
      base_poses_from_motion(rig, elsewhere, BaseReference::RigRest)[0].isApprox(rest, 1e-6));
  BaseReference parsed = BaseReference::FirstFrame;
  CHECK(parse_base_reference("rig-rest", parsed));
  CHECK(parsed == BaseReference::RigRest);
  CHECK(base_reference_name(BaseReference::FirstFrame) == "first-frame");
  CHECK_FALSE(parse_base_reference("absolute", parsed));
}

TEST_CASE("a fixed base stays at rest whatever the motion") {
  const Rig rig = test::box_finger();
  Motion motion;
  motion.frames = {frame_at({0, 0, 0}, Eigen::Matrix3d::Identity()),
                   frame_at({0, 0, 1}, Eigen::Matrix3d::Identity())};
  CHECK(replay_base_poses(rig, motion, BaseReference::Fixed).empty());
  CHECK(replay_base_poses(rig, motion, BaseReference::FirstFrame).size() == 2);
  BaseReference parsed = BaseReference::FirstFrame;
  CHECK(parse_base_reference("fixed", parsed));
  CHECK(parsed == BaseReference::Fixed);
}
