#include <catch2/catch.hpp>

#include <cmath>

#include "lib/core/error.h"
#include "lib/motion/mocap_to_vectors.h"
#include "lib/motion/pose_differential.h"
#include "tests/unit/test_support.h"

using namespace sinew;

namespace {

const double kPi = std::acos(-1.0);

// Root "Base" at (0, 0, 0) cm, "Mid" 10 cm along x, "Tip" 5 cm further with an End Site 2 cm
// beyond; frame f turns Mid by f·30 degrees about z.
SkeletonClip bend_clip(int frames) {
  SkeletonClip clip;
  clip.source = "bend.bvh";
  clip.frame_time = 0.1;
  clip.joints = {
      {"Base", -1, false}, {"Mid", 0, false}, {"Tip", 1, false}, {"Tip End Site", 2, true}};
  for (int f = 0; f < frames; ++f) {
    std::vector<JointPose> poses(4);
    poses[1].translation = {10, 0, 0};
    poses[1].rotation = Eigen::AngleAxisd(f * kPi / 6, Eigen::Vector3d::UnitZ());
    poses[2].translation = {5, 0, 0};
    poses[3].translation = {2, 0, 0};
    clip.frames.push_back(poses);
  }
  return clip;
}

}  // namespace

TEST_CASE("mocap-to-vectors runs from joint to joint, then to the End Site, in metres") {
  Motion motion = mocap_to_vectors(bend_clip(4), one_chain({"Base", "Mid", "Tip"}));
  REQUIRE(motion.frames.size() == 4);
  CHECK(motion.frame_time == 0.1);
  CHECK(motion.frames[3].number == 4);
  const VectorChain& chain = motion.frames[3].chains[0];  // Mid turned 90 degrees
  REQUIRE(chain.vectors.size() == 3);
  CHECK(chain.vectors[0].coords.isApprox(Eigen::Vector3d(0.1, 0, 0), 1e-15));
  CHECK(chain.vectors[1].coords.isApprox(Eigen::Vector3d(0, 0.05, 0), 1e-15));
  CHECK(chain.vectors[2].coords.isApprox(Eigen::Vector3d(0, 0.02, 0), 1e-15));
  CHECK(chain.vectors[1].angles.isApprox(Eigen::Vector3d(kPi / 2, 0, kPi / 2), 1e-15));
  CHECK(chain.endnode.isApprox(Eigen::Vector3d(0.1, 0.07, 0), 1e-15));
  CHECK(chain.R_WR->isIdentity());
  // Without the End Site's joint, the chain ends at the last joint named.
  MocapOptions two = one_chain({"Mid", "Base"});
  CHECK(mocap_to_vectors(bend_clip(1), two).frames[0].chains[0].vectors.size() == 1);
}

TEST_CASE("mocap-to-vectors keeps a frame range, resamples with slerp, maps names and mirrors") {
  MocapOptions options = one_chain({"root", "Mid", "Tip"});
  options.joint_map = {{"root", "Base"}};
  options.first_frame = 2;
  options.last_frame = 3;
  options.frame_rate = 20;  // twice the clip's rate: one frame between 2 and 3, at 45 degrees
  Motion motion = mocap_to_vectors(bend_clip(4), options);
  REQUIRE(motion.frames.size() == 3);
  CHECK(motion.frame_time == 0.05);
  Eigen::Vector3d halfway(std::cos(kPi / 4), std::sin(kPi / 4), 0);
  CHECK(motion.frames[1].chains[0].vectors[1].coords.isApprox(0.05 * halfway, 1e-15));
  options.mirror_axis = 0;
  Motion mirrored = mocap_to_vectors(bend_clip(4), options);
  const VectorChain& m = mirrored.frames[1].chains[0];
  CHECK(m.vectors[1].coords.isApprox(0.05 * Eigen::Vector3d(-halfway.x(), halfway.y(), 0), 1e-15));
  CHECK(m.vectors[1].angles.isApprox(direction_angles(m.vectors[1].coords), 1e-15));
  CHECK(m.R_WR->isApprox(Eigen::Matrix3d::Identity()));
}

TEST_CASE("mirroring keeps a root frame a rotation, the mirror image of the bone's") {
  Motion motion = mocap_to_vectors(bend_clip(3), one_chain({"Mid", "Tip"}));
  mirror_motion(motion, 1);
  const Eigen::Matrix3d& R = *motion.frames[2].chains[0].R_WR;  // 60 degrees about z, mirrored in y
  CHECK(R.determinant() == Approx(1));
  CHECK(R.isApprox(Eigen::Matrix3d(Eigen::AngleAxisd(-kPi / 3, Eigen::Vector3d::UnitZ())), 1e-15));
}

TEST_CASE("mocap-to-vectors errors name the joints, the frames and the zero-length vector") {
  CHECK_THROWS_WITH(mocap_to_vectors(bend_clip(2), one_chain({"Base", "Knee"})),
                    "chain 0: no joint 'Knee'; the joints are: Base, Mid, Tip");
  MocapOptions mapped = one_chain({"Base", "MCP"});
  mapped.joint_map = {{"MCP", "Index1"}};
  CHECK_THROWS_WITH(
      mocap_to_vectors(bend_clip(2), mapped),
      "chain 0: no joint 'Index1' (mapped from 'MCP'); the joints are: Base, Mid, Tip");
  MocapOptions range = one_chain({"Base", "Mid"});
  range.last_frame = 3;
  CHECK_THROWS_WITH(mocap_to_vectors(bend_clip(2), range),
                    "frames 1 to 3 are not within the input's frames 1 to 2");
  CHECK_THROWS_WITH(mocap_to_vectors(bend_clip(2), one_chain({"Mid", "Mid"})),
                    "frame 1, chain 0: vector 0 (Mid to Mid) has zero length");
  CHECK_THROWS_WITH(mocap_to_vectors(bend_clip(2), one_chain({"Base"})),
                    Catch::Contains("name at least two joints"));
  CHECK_THROWS_WITH(mocap_to_vectors(bend_clip(0), one_chain({"Base", "Mid"})),
                    "the input has no frames");
}

TEST_CASE(
    "resampling interpolates between neighbouring frames and ends at or before the clip's end") {
  SkeletonClip clip = bend_clip(3);  // 0.2 s long
  SkeletonClip slower = resample(clip, 0.08);
  REQUIRE(slower.frames.size() == 3);  // at 0, 0.08 and 0.16 s
  double angle = Eigen::AngleAxisd(slower.frames[2][1].rotation).angle();
  CHECK(angle == Approx(1.6 * kPi / 6));
  CHECK(resample(clip, 0.1).frames.size() == 3);
  JointPose a, b;
  b.translation = {2, 0, 0};
  b.scale = {3, 3, 3};
  JointPose mid = interpolate(a, b, 0.25);
  CHECK(mid.translation.x() == 0.5);
  CHECK(mid.scale.x() == 1.5);
}

TEST_CASE(
    "reworking vectors keeps a frame range renumbered from 1 and refuses what needs a skeleton") {
  Motion motion = mocap_to_vectors(bend_clip(4), one_chain({"Base", "Mid", "Tip"}));
  MocapOptions options;
  options.first_frame = 3;
  Motion kept = rework_vectors(motion, options, "in.vec");
  REQUIRE(kept.frames.size() == 2);
  CHECK(kept.frames[0].number == 1);
  CHECK(kept.frames[0].chains[0].vectors[1].coords == motion.frames[2].chains[0].vectors[1].coords);
  options.frame_rate = 60;
  CHECK_THROWS_WITH(rework_vectors(motion, options, "in.vec"),
                    Catch::Contains("need skeletal motion"));
}

TEST_CASE(
    "a root frame is the root joint's turn from the clip's rest pose, whatever its joint frame",
    "[mocap_to_vectors]") {
  // The same bend, its Mid joint's frame turned at rest by 40° about x (as a glTF node's own
  // rotation, or an FBX joint orient, turns it) and its children's offsets written in that frame.
  SkeletonClip plain = bend_clip(3);
  SkeletonClip oriented = plain;
  const Eigen::Quaterniond orient(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()));
  for (std::vector<JointPose>& frame : oriented.frames) {
    frame[1].rotation = frame[1].rotation * orient;
    frame[2].translation = orient.conjugate() * frame[2].translation;
    frame[2].rotation = orient.conjugate() * frame[2].rotation * orient;
  }
  oriented.rest = oriented.frames.front();
  MocapOptions options;
  options.chains = {{"Mid", "Tip"}};
  const Motion a = mocap_to_vectors(plain, options), b = mocap_to_vectors(oriented, options);
  for (std::size_t f = 0; f < 3; ++f) {
    CHECK(b.frames[f].chains[0].R_WR->isApprox(*a.frames[f].chains[0].R_WR, 1e-12));
    CHECK((b.frames[f].chains[0].endnode - a.frames[f].chains[0].endnode).norm() < 1e-15);
  }
  CHECK(b.frames[0].chains[0].R_WR->isApprox(Eigen::Matrix3d::Identity(), 1e-12));  // the rest pose
}

TEST_CASE("a joint at its parent's point in every frame is merged into the next bone, once") {
  // "Knuckle" sits on Mid (a zero offset, as CMU's RightFingerBase on RightHand) and carries
  // Tip: the chain Base, Mid, Knuckle, Tip draws the bones Base-Mid and Mid-Tip.
  SkeletonClip clip = bend_clip(3);
  clip.joints = {{"Base", -1, false},
                 {"Mid", 0, false},
                 {"Knuckle", 1, false},
                 {"Tip", 2, false},
                 {"Tip End Site", 3, true}};
  for (std::vector<JointPose>& poses : clip.frames) poses.insert(poses.begin() + 2, JointPose{});
  std::vector<std::string> warnings;
  const Motion motion =
      mocap_to_vectors(clip, one_chain({"Base", "Mid", "Knuckle", "Tip"}), &warnings);
  const Motion plain = mocap_to_vectors(bend_clip(3), one_chain({"Base", "Mid", "Tip"}));
  REQUIRE(motion.frames.size() == 3);
  for (std::size_t f = 0; f < 3; ++f) {
    const VectorChain &a = motion.frames[f].chains[0], &b = plain.frames[f].chains[0];
    REQUIRE(a.vectors.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) CHECK(a.vectors[k].coords == b.vectors[k].coords);
  }
  CHECK(warnings == std::vector<std::string>{
                        "bend.bvh: warning: chain 0: joint 'Knuckle' is where 'Mid' is in every "
                        "frame (a zero offset): merged into one bone with the next"});
  CHECK_THROWS_WITH(mocap_to_vectors(clip, one_chain({"Mid", "Knuckle"})),
                    "chain 0: its joints are all at one point in every frame: no bone to draw");
}
