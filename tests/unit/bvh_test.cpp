#include <catch2/catch.hpp>

#include "formats/bvh.h"
#include "lib/core/error.h"
#include "lib/geometry/maya_matrix.h"
#include "lib/motion/skeleton_clip.h"
#include "tests/unit/test_support.h"

using namespace sinew;

namespace {

// A root with six channels and a child with its rotations in `child_order`, one frame.
std::string two_joints(const std::string& child_order, const std::string& frame) {
  return "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
         "Zrotation Xrotation "
         "Yrotation\n  JOINT Knee\n  {\n    OFFSET 0 1 0\n    CHANNELS 2 " +
         child_order +
         "\n    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\nMOTION\nFrames: 1\nFrame Time: "
         "0.04\n" +
         frame + "\n";
}

Eigen::Vector3d position(const SkeletonClip& clip, const std::string& joint,
                         std::size_t frame = 0) {
  return world_transforms(clip, frame)[clip.find_joint(joint)].translation();
}

std::string error_of(const std::string& text) {
  return error_text([&] { parse_bvh("t.bvh", text); });
}

}  // namespace

TEST_CASE("BVH joints compose offset, position channels and rotations in the order written") {
  // Root at (1, 2, 3) turned 90 degrees about z: the child's offset (0, 1, 0) points along −x.
  SkeletonClip clip = parse_bvh("t.bvh", two_joints("Xrotation Zrotation", "1 2 3 90 0 0 0 0"));
  REQUIRE(clip.joints.size() == 3);
  CHECK(clip.joints[2].name == "Knee End Site");
  CHECK(clip.joints[2].end_site);
  CHECK(clip.frame_time == 0.04);
  CHECK(position(clip, "Knee").isApprox(Eigen::Vector3d(0, 2, 3), 1e-12));
  // Knee: Rx(90)·Rz(90) takes the End Site's (0, 1, 0) to (−1, 0, 0)...
  SkeletonClip xz = parse_bvh("t.bvh", two_joints("Xrotation Zrotation", "0 0 0 0 0 0 90 90"));
  CHECK(position(xz, "Knee End Site").isApprox(Eigen::Vector3d(-1, 1, 0), 1e-12));
  // ...and Rz(90)·Rx(90) takes it to (0, 0, 1).
  SkeletonClip zx = parse_bvh("t.bvh", two_joints("Zrotation Xrotation", "0 0 0 0 0 0 90 90"));
  CHECK(position(zx, "Knee End Site").isApprox(Eigen::Vector3d(0, 1, 1), 1e-12));
}

TEST_CASE("BVH reads several roots, CRLF line ends, braces against names and lower-case channels") {
  std::string text =
      "HIERARCHY\r\nROOT A{\r\nOFFSET 1 0 0\r\nCHANNELS 3 zrotation yrotation xrotation\r\n}\r\n"
      "ROOT B\r\n{\r\nOFFSET 0 0 5\r\nCHANNELS 3 Xposition Yposition Zposition\r\n"
      "End Site\r\n{\r\nOFFSET 0 0 1\r\n}\r\n}\r\nMOTION\r\nFrames: 2\r\nFrame Time: 0.0333333\r\n"
      "0 0 0 1 1 1\r\n0 0 0 2 2 2\r\n";
  SkeletonClip clip = parse_bvh("t.bvh", text);
  CHECK(clip.joints.size() == 3);
  CHECK(clip.joints[1].parent == -1);
  REQUIRE(clip.frames.size() == 2);
  CHECK(position(clip, "B End Site", 1).isApprox(Eigen::Vector3d(2, 2, 8), 1e-12));
}

TEST_CASE("the sample forefinger BVH starts at the rig's rest pose") {
  SkeletonClip clip = read_bvh_file(SINEW_SOURCE_DIR "/samples/forefinger/forefinger.bvh");
  CHECK(clip.frames.size() == 308);
  CHECK(clip.frame_time == Approx(1.0 / 30));
  CHECK(clip.joint_names() == "WristJnt, MCPJnt, PIPJnt, DIPJnt");
  // forefinger.jnt's PIPJnt and forefinger.end's point, cm.
  CHECK(position(clip, "PIPJnt")
            .isApprox(Eigen::Vector3d(-9.111888256, 9.074044594, 1.720138193), 1e-6));
  CHECK(position(clip, "DIPJnt End Site")
            .isApprox(Eigen::Vector3d(-12.88794707, 6.529908363, 1.065800936), 1e-6));
  // Flexion moves the tip towards −y.
  CHECK(position(clip, "DIPJnt End Site", 10).y() < 6.529908363 - 0.5);
}

TEST_CASE("a BVH's frame lines count, not its Frames:, which a warning names when it differs") {
  const SkeletonClip more =
      parse_bvh("t.bvh", two_joints("Xrotation Zrotation", "0 0 0 0 0 0 0 0\n0 0 0 0 0 0 10 0"));
  CHECK(more.frames.size() == 2);
  CHECK(more.warnings ==
        std::vector<std::string>{
            "t.bvh:17: warning: Frames: 1 but the file has 2 frame lines: all of them are read"});
  // No frame line at all: the skeleton's rest pose is its one frame.
  const SkeletonClip none = parse_bvh("t.bvh", two_joints("Xrotation Zrotation", ""));
  REQUIRE(none.frames.size() == 1);
  CHECK(position(none, "Knee End Site").y() == 2);
  CHECK(none.warnings.size() == 2);
  CHECK(parse_bvh("t.bvh", two_joints("Xrotation Zrotation", "0 0 0 0 0 0 0 0")).warnings.empty());
}

TEST_CASE("BVH errors name the file and line") {
  CHECK(error_of("") == "t.bvh:1: empty file");
  CHECK(error_of(two_joints("Xrotation Wrotation", "0 0 0 0 0 0 0 0")) ==
        "t.bvh:9: unknown channel 'Wrotation' of 'Knee' (channels are Xposition, Yposition, "
        "Zposition, "
        "Xrotation, Yrotation, Zrotation)");
  CHECK(error_of(two_joints("Xrotation Xrotation", "0 0 0 0 0 0 0 0")) ==
        "t.bvh:9: channel 'Xrotation' of 'Knee' given twice");
  CHECK(error_of(two_joints("Xrotation", "0 0 0 0 0 0 0")) ==
        "t.bvh:9: CHANNELS of 'Knee' says 2 channels but lists 1");
  CHECK(error_of(two_joints("Xrotation Zrotation", "0 0 0 0 0 0 0")) ==
        "t.bvh:19: frame 1 has 7 values; the hierarchy has 8 channels");
  CHECK(error_of(two_joints("Xrotation Zrotation", "0 0 0 0 0 0 0 nan")) ==
        "t.bvh:19: channel value: 'nan' is not a finite number");
  CHECK(error_of("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n") ==
        "t.bvh:5: unexpected end of file in joint 'A'");
  CHECK(error_of("HIERARCHY\nROOT A\n{\nOFFSET 0 0\nCHANNELS 1 Xrotation\n}\n") ==
        "t.bvh:4: missing a coordinate of OFFSET");
}

TEST_CASE("a clip written as BVH reads back to the same poses") {
  SkeletonClip clip;
  clip.frame_time = 0.04;
  clip.joints = {
      {"Base", -1, false}, {"Knuckle", 0, false}, {"Tip", 1, false}, {"Tip End Site", 2, true}};
  auto pose = [](Eigen::Vector3d p, double angle, Eigen::Vector3d axis) {
    JointPose joint;
    joint.translation = p;
    joint.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
    return joint;
  };
  for (int f = 0; f < 3; ++f) {
    clip.frames.push_back(
        {pose({1.0 + f, 2, 3}, 0.1 * f, {0, 0, 1}), pose({-4, 0, 0.5}, 0.4 * f, {0.2, 0.3, 1}),
         pose({-2, 0, 0}, -0.3 * f, {1, 0, 0}), pose({-1.5, 0, 0}, 0, {0, 0, 1})});
  }
  const std::string text = format_bvh(clip);
  CHECK(text.find("ROOT Base") != std::string::npos);
  CHECK(text.find("CHANNELS 3 Zrotation Xrotation Yrotation") != std::string::npos);
  CHECK(text.find("End Site") != std::string::npos);
  const SkeletonClip back = parse_bvh("replay.bvh", text);
  REQUIRE(back.joints.size() == 4);
  CHECK(back.joints[3].name == "Tip End Site");
  CHECK(back.frame_time == 0.04);
  REQUIRE(back.frames.size() == 3);
  for (int f = 0; f < 3; ++f) {
    for (std::size_t j = 0; j < 4; ++j) {
      CHECK(back.frames[f][j].translation.isApprox(clip.frames[f][j].translation, 1e-12));
      CHECK(back.frames[f][j].rotation.angularDistance(clip.frames[f][j].rotation) < 1e-12);
    }
  }
  clip.frames[1][2].translation.x() += 0.1;  // a joint that slides
  CHECK_THROWS_WITH(format_bvh(clip), Catch::Contains("'Tip' moves in its parent"));
}

TEST_CASE(
    "BVH writes its rotations in any order, and reads back to the same poses; its rest pose is its "
    "HIERARCHY") {
  SkeletonClip clip = parse_bvh("t.bvh", two_joints("Zrotation Xrotation", "1 2 3 30 -50 0 20 75"));
  CHECK(clip.rest.size() == 3);
  CHECK(clip.rest[1].translation == Eigen::Vector3d(0, 1, 0));
  CHECK(clip.rest[1].rotation.isApprox(Eigen::Quaterniond::Identity()));
  for (const std::string order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    const SkeletonClip back = parse_bvh("back.bvh", format_bvh(clip, order));
    CHECK(format_bvh(clip, order)
              .find("CHANNELS 3 " + std::string(1, order[0]) + "rotation " + order[1] +
                    "rotation " + order[2] + "rotation") != std::string::npos);
    const std::vector<Eigen::Affine3d> a = world_transforms(clip, 0), b = world_transforms(back, 0);
    for (std::size_t j = 0; j < a.size(); ++j) CHECK(b[j].isApprox(a[j], 1e-12));
  }
  CHECK_THROWS_WITH(format_bvh(clip, "XXY"),
                    "BVH: rotation order 'XXY' is not X, Y and Z in some order");
}
