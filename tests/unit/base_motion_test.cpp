#include <catch2/catch.hpp>

#include "lib/core/error.h"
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
  motion.frames = {frame_at({5, 6, 7}, Eigen::Matrix3d::Identity()), frame_at({5, 6.5, 7}, Eigen::Matrix3d::Identity()),
                   frame_at({5, 6, 7}, turn)};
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
