#include <catch2/catch.hpp>

#include <cmath>

#include "formats/fbx_animation.h"
#include "lib/core/error.h"

using namespace sinew;

namespace {

// Written by tests/golden/mocap-to-vectors/make_fbx_fixtures.py (its docstring says what moves).
const std::string kChain =
    SINEW_SOURCE_DIR "/tests/golden/mocap-to-vectors/fbx-animation/chain.fbx";

}  // namespace

TEST_CASE("FBX animation stacks read through assimp, sampled between their keys") {
  if (!can_read_fbx()) {
    CHECK_THROWS_WITH(read_fbx_animation(kChain, "", 4), Catch::Contains("without assimp"));
    return;
  }
  SkeletonClip clip = read_fbx_animation(kChain, "", 4);
  REQUIRE(clip.units_per_metre);
  CHECK(*clip.units_per_metre == 100);  // UnitScaleFactor 1: centimetres
  REQUIRE(clip.frames.size() == 5);
  const int mid = clip.find_joint("Mid");
  REQUIRE(mid >= 0);
  CHECK(clip.joints[clip.find_joint("End")].parent == clip.find_joint("Tip"));
  Eigen::AngleAxisd quarter(clip.frames[1][mid].rotation);  // 0.25 s: halfway to the 45-degree key
  CHECK(quarter.angle() == Approx(std::acos(-1.0) / 8).epsilon(1e-6));
  CHECK(clip.frames[0][mid].translation.isApprox(Eigen::Vector3d(10, 0, 0), 1e-6));
  SkeletonClip lift = read_fbx_animation(kChain, "lift", 2);
  CHECK(lift.frames[1][clip.find_joint("Base")].translation.y() == Approx(5).epsilon(1e-6));
  CHECK_THROWS_WITH(read_fbx_animation(kChain, "wave", 30),
                    "no animation 'wave'; the animations are: 0 'bend', 1 'lift'");
}
