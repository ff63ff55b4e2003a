#include <catch2/catch.hpp>

#include "lib/simulation/replay_motion.h"
#include "tests/unit/test_rigs.h"

using namespace sinew;

namespace {

Replay flexing(const Rig& rig) {
  const auto world = make_physics_world(rig, PhysicsOptions{});
  ConstantActivations source(rig, {{"flexor", 0.7}});
  MuscleDrive drive(rig, {});
  ReplayOptions options;
  options.frames = 12;
  return replay(*world, source, drive, options);
}

}  // namespace

TEST_CASE("a replay's vector chains run through the joints to the fingertip") {
  const Rig rig = test::box_finger();
  const Replay replay = flexing(rig);
  const Motion motion = replay_vectors(rig, replay, {{"MCP", "PIP", "DIP"}});
  REQUIRE(motion.frames.size() == 12);
  CHECK(*motion.frame_time == Approx(1.0 / 30));
  const VectorChain& last = motion.frames.back().chains[0];
  CHECK(last.vectors.size() == 3);
  CHECK(last.endnode.isApprox(replay.tip_W.back()[0], 1e-12));
  CHECK(last.vectors[0].pos.isApprox(rig.joints[0].X_WJ.translation(), 1e-9));  // the MCP stays put
}

TEST_CASE("a replay on the rig's skeleton puts its End Site at the fingertip") {
  const Rig rig = test::box_finger();
  const Replay replay = flexing(rig);
  const SkeletonClip clip = replay_skeleton(rig, replay);
  REQUIRE(clip.joints.size() == 5);  // the base, MCP, PIP, DIP, the End Site
  CHECK(clip.joints[0].name == "Base");
  CHECK(clip.joints[2].name == "PIP");
  CHECK(clip.joints[2].parent == 1);
  CHECK(clip.joints[4].end_site);
  // At rest every rotation is 0, and offsets are the joints' places, in centimetres.
  for (const JointPose& pose : clip.frames[0])
    CHECK(pose.rotation.angularDistance(Eigen::Quaterniond::Identity()) < 1e-9);
  CHECK(clip.frames[0][2].translation.isApprox(Eigen::Vector3d(-4.1, 0, 0), 1e-9));
  for (std::size_t f : {std::size_t{0}, std::size_t{11}}) {
    const std::vector<Eigen::Affine3d> X_WJ = world_transforms(clip, f);
    CHECK((X_WJ[4].translation() / 100).isApprox(replay.tip_W[f][0], 1e-9));
  }
  CHECK(clip.frames[11][1].rotation.angularDistance(Eigen::Quaterniond::Identity()) >
        0.1);  // the MCP flexed
}
