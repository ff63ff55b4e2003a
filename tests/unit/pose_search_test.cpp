#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "lib/core/error.h"
#include "lib/motion/pose_search.h"

using namespace sinew;

namespace {

// A motion of a 2-vector chain whose second vector turns 0.01·f rad about z at frame f
// (numbered f + 1); with `root_frames`, each chain carries the identity as its root frame.
Motion turning(int frames, bool root_frames = true) {
  Motion motion;
  for (int f = 0; f < frames; ++f) {
    double a = 0.01 * f;
    MotionFrame frame;
    frame.number = f + 1;
    frame.chains.push_back(make_vector_chain(
        0, {{0, 0, 0}, {1, 0, 0}, {1 + std::cos(a), std::sin(a), 0}}, {}, "test"));
    if (root_frames) frame.chains.back().R_WR = Eigen::Matrix3d::Identity();
    motion.frames.push_back(frame);
  }
  return motion;
}

}  // namespace

TEST_CASE(
    "find_poses returns the frames within the threshold, best first, with the RMS differential") {
  Motion motion = turning(100);
  PoseTable table = make_pose_table(motion, PoseSpace::Global);
  CHECK(table.frames() == 100);
  CHECK(table.vectors_per_frame == 2);
  // Query frame 47: frame 47 ± k differs by ε_prime = 0.01·k on one vector of two: RMS 0.01·k/√2.
  std::vector<PoseMatch> matches = find_poses(table, table.frame_angles(46), 0.015);
  REQUIRE(matches.size() == 5);
  CHECK(matches[0].frame == 47);
  CHECK(matches[0].rms == 0);
  CHECK(matches[1].frame == 46);  // ties broken by frame number
  CHECK(matches[2].frame == 48);
  CHECK(matches[1].rms == Approx(0.01 / std::sqrt(2.0)));
  CHECK(matches[4].rms == Approx(0.02 / std::sqrt(2.0)));
  // The same value as the pose differential itself.
  std::vector<Eigen::Vector3d> a, b;
  append_frame_angles(motion.frames[46], PoseSpace::Global, a);
  append_frame_angles(motion.frames[48], PoseSpace::Global, b);
  CHECK(matches[4].rms == rms_differential(a, b));
  CHECK(find_poses(table, table.frame_angles(46), 0.015, 2).size() == 2);
  CHECK(find_poses(table, table.frame_angles(46), 0).size() == 1);
}

TEST_CASE("local comparison uses root frames only where both motions carry them") {
  CHECK(local_space(turning(2), turning(2)) == PoseSpace::LocalRootFrame);
  CHECK(local_space(turning(2), turning(2, false)) == PoseSpace::LocalRootVector);
  CHECK_THROWS_WITH(make_pose_table(turning(2, false), PoseSpace::LocalRootFrame),
                    Catch::Contains("no root frame"));
}

TEST_CASE("frames are found by number, and a missing one says which the file has") {
  Motion motion = turning(3);
  CHECK(frame_index(motion, 2, "m.vec") == 1);
  CHECK_THROWS_WITH(frame_index(motion, 7, "m.vec"), "no frame 7 (the file has frames 1 to 3)");
}
