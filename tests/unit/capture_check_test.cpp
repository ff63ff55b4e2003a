#include "lib/control/capture_check.h"

#include <catch2/catch.hpp>

#include "error_text.h"
#include "forefinger_sample.h"
#include "lib/control/rig_chain.h"
#include "lib/physics/physics_world.h"
#include "lib/rig/forward_kinematics.h"

using namespace sinew;

namespace {

const double kDegree = 3.14159265358979323846 / 180;

// The forefinger's chain at coordinates q (abduction, MCP, PIP, DIP), one frame.
Motion clip_at(const Rig& rig, const Eigen::Vector4d& q) {
  JointCoordinates joint_q = rest_coordinates(rig);
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    joint_q[coordinates[i].joint][coordinates[i].axis] = q[static_cast<Eigen::Index>(i)];
  Motion motion;
  motion.frames.resize(1);
  motion.frames[0].chains.push_back(
      rig_vector_chain(rig_chains(rig).front(), forward_kinematics(rig, joint_q).X_WB, 0));
  return motion;
}

}  // namespace

TEST_CASE("a capture of the rig's own chains fits it without a word", "[capture_check]") {
  const Rig rig = test::forefinger_rig();
  CHECK(check_capture_on_rig(rig,
                             clip_at(rig, {-8 * kDegree, 50 * kDegree, 70 * kDegree, 40 * kDegree}),
                             StartPose::Captured, "clip.vec")
            .empty());
}

TEST_CASE("root frames turned from the rig's are refused, or warned of when a little off",
          "[capture_check]") {
  const Rig rig = test::forefinger_rig();
  Motion turned = clip_at(rig, {0, 40 * kDegree, 60 * kDegree, 30 * kDegree});
  // The root frame of a BVH whose root stands turned by 90° about y: the points are right.
  *turned.frames[0].chains[0].R_WR =
      *turned.frames[0].chains[0].R_WR * Eigen::AngleAxisd(-90 * kDegree, Eigen::Vector3d::UnitY());
  const std::string refused =
      test::error_text([&] { check_capture_on_rig(rig, turned, StartPose::Rest, "turned.vec"); });
  CHECK(refused.rfind("turned.vec: frame 1: measured in its root frames, the clip's first pose is ",
                      0) == 0);
  CHECK(refused.find("the root frames disagree with the rig's (refused past 20.000°)") !=
        std::string::npos);
  CHECK(refused.find("fit the capture onto the rig") != std::string::npos);

  Motion tilted = clip_at(rig, {0, 40 * kDegree, 60 * kDegree, 30 * kDegree});
  *tilted.frames[0].chains[0].R_WR =
      *tilted.frames[0].chains[0].R_WR * Eigen::AngleAxisd(6 * kDegree, Eigen::Vector3d::UnitX());
  const std::vector<std::string> warnings =
      check_capture_on_rig(rig, tilted, StartPose::Rest, "tilted.vec");
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("tilted.vec: warning: frame 1: measured in its root frames") == 0);
}

TEST_CASE("a first pose past the rig's limits is warned of with the start pose's miss",
          "[capture_check]") {
  const Rig rig = test::forefinger_rig();
  // The PIP at 125°, past its 110°.
  const Motion past = clip_at(rig, {0, 30 * kDegree, 125 * kDegree, 20 * kDegree});
  CHECK(check_capture_on_rig(rig, past, StartPose::Rest, "past.vec").empty());
  const std::vector<std::string> warnings =
      check_capture_on_rig(rig, past, StartPose::Captured, "past.vec");
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("past.vec: warning: frame 1: the replay's start pose misses the clip's "
                         "first pose by up to ") == 0);
}

TEST_CASE("a clip far past the rig's limits is not taken for turned root frames",
          "[capture_check]") {
  const Rig rig = test::forefinger_rig();
  // The PIP at 150°, 40° past its limit, the root frame tilted: the fit misses by more than
  // the refusal's 20° in either frame, the root frames cost it only a few degrees.
  Motion past = clip_at(rig, {0, 30 * kDegree, 150 * kDegree, 20 * kDegree});
  *past.frames[0].chains[0].R_WR =
      *past.frames[0].chains[0].R_WR * Eigen::AngleAxisd(25 * kDegree, Eigen::Vector3d::UnitX());
  std::vector<std::string> warnings;
  REQUIRE_NOTHROW(warnings = check_capture_on_rig(rig, past, StartPose::Captured, "past.vec"));
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].find("past.vec: warning: frame 1: measured in its root frames, the clip's "
                         "first pose is ") == 0);
  CHECK(warnings[1].find("the replay's start pose misses the clip's first pose by up to ") !=
        std::string::npos);
}
