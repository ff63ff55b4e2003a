#include <catch2/catch.hpp>

#include <cmath>

#include "formats/gltf_animation.h"
#include "lib/core/error.h"

using namespace sinew;

namespace {

// Written by tests/golden/mocap-to-vectors/make_gltf_fixtures.py (its docstring says what moves).
const std::string kFinger =
    SINEW_SOURCE_DIR "/tests/golden/mocap-to-vectors/gltf-animation/finger.gltf";
const std::string kFingerGlb =
    SINEW_SOURCE_DIR "/tests/golden/mocap-to-vectors/gltf-binary/finger.glb";
const double kPi = std::acos(-1.0);

double angle_about_z(const JointPose& pose) {
  Eigen::AngleAxisd a(pose.rotation);
  return a.angle() * (a.axis().z() < 0 ? -1 : 1);
}

}  // namespace

TEST_CASE("glTF channels are sampled with LINEAR slerp, STEP and scale") {
  for (const std::string& path : {kFinger, kFingerGlb}) {
    SkeletonClip clip = read_gltf_animation(path, "", 4);
    CHECK(clip.joint_names() == "Root, Mid, Tip, End");
    CHECK(clip.frame_time == 0.25);
    REQUIRE(clip.frames.size() == 5);  // 0 to 1 s
    const int mid = clip.find_joint("Mid"), root = clip.find_joint("Root"),
              tip = clip.find_joint("Tip");
    CHECK(angle_about_z(clip.frames[1][mid]) == Approx(kPi / 8));
    CHECK(angle_about_z(clip.frames[2][mid]) == Approx(kPi / 4));
    CHECK(clip.frames[1][root].translation.y() == 0);  // STEP: before its second key at 0.5 s
    CHECK(clip.frames[2][root].translation.y() == Approx(0.1));
    CHECK(clip.frames[3][tip].scale.x() == Approx(1.75));
    CHECK(clip.frames[0][mid].translation.x() == Approx(0.1));  // the node's own translation
  }
}

TEST_CASE("glTF CUBICSPLINE rotations follow the Hermite blend of the keys, normalised") {
  SkeletonClip clip = read_gltf_animation(kFinger, "curl", 4);
  const int tip = clip.find_joint("Tip");
  // Zero tangents: q(u) ∝ h00·q0 + h01·q1 with h01(0.25) = 0.15625, so tan(θ/2) = h01·sin(π/4) /
  // (h00 + h01·cos(π/4)).
  double h01 = 0.15625, h00 = 1 - h01;
  double expected = 2 * std::atan2(h01 * std::sin(kPi / 4), h00 + h01 * std::cos(kPi / 4));
  CHECK(angle_about_z(clip.frames[1][tip]) == Approx(expected));
  CHECK(angle_about_z(clip.frames[2][tip]) == Approx(kPi / 4));
  CHECK(read_gltf_animation(kFinger, "1", 4).frames.size() == 5);
}

TEST_CASE("glTF errors name the file") {
  CHECK_THROWS_WITH(read_gltf_animation(kFinger, "wave", 30),
                    "no animation 'wave'; the animations are: 0 'bend', 1 'curl'");
  CHECK_THROWS_WITH(read_gltf_animation(kFinger, "", 0), "the sample rate must be positive");
  CHECK_THROWS_AS(
      read_gltf_animation(
          SINEW_SOURCE_DIR "/tests/golden/mocap-to-vectors/error-gltf-syntax/finger.gltf", "", 30),
      Error);
}
