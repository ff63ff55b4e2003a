#include "lib/control/rig_chain.h"

#include <catch2/catch.hpp>

#include "forefinger_sample.h"
#include "formats/motion_input.h"
#include "lib/motion/pose_differential.h"
#include "test_rigs.h"

using sinew::test::sample_path;

namespace {

std::vector<Eigen::Isometry3d> rest_poses(const sinew::Rig& rig) {
  std::vector<Eigen::Isometry3d> X_WB;
  for (const sinew::Body& body : rig.bodies) X_WB.push_back(body.X_WB);
  return X_WB;
}

}  // namespace

TEST_CASE("the forefinger's chain runs WristJnt, MCP, PIP, DIP, fingertip", "[rig_chain]") {
  const sinew::Rig rig = sinew::test::forefinger_rig();
  const sinew::RigChain chain = sinew::rig_chains(rig).front();
  REQUIRE(chain.points.size() == 5);
  CHECK(chain.points[0].name == "WristJnt");
  CHECK(chain.points[1].name == "MCPJnt");
  CHECK(chain.points[2].name == "PIPJnt");
  CHECK(chain.points[3].name == "DIPJnt");
  CHECK(chain.points[4].name == rig.end_effectors[0].name);
  CHECK(rig.bodies[chain.root_body].name == "MetacarpalPhalange");
  CHECK(chain.bodies.size() == 4);
  CHECK(sinew::rig_chain(rig, {"MCPJnt", "PIPJnt"}).points.size() == 2);  // not to the end effector
  CHECK_THROWS_WITH(sinew::rig_chain(rig, {"MCPJnt", "DIPJnt"}),
                    "joint DIPJnt does not follow MCPJnt in rig " + rig.name);
  // every muscle of the sample inserts on the finger
  CHECK(sinew::chain_muscles(rig, chain).size() == 8);

  // at rest, the joints are where the .jnt puts them
  const sinew::VectorChain vectors = sinew::rig_vector_chain(chain, rest_poses(rig), 0);
  CHECK(vectors.vectors[1].pos.isApprox(rig.find_joint("MCPJnt")->X_WJ.translation(), 1e-12));
  CHECK(vectors.endnode.isApprox(
      rig.bodies[rig.body_index("DistalPhalange")].X_WB * rig.end_effectors[0].p_BE_B, 1e-12));
  CHECK(vectors.R_WR->isApprox(Eigen::Matrix3d::Identity()));
}

TEST_CASE("at rest the rig's chain is the captured sample's first pose", "[rig_chain]") {
  const sinew::Rig rig = sinew::test::forefinger_rig();
  sinew::MotionConversion conversion;
  conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  const sinew::Motion motion =
      sinew::read_motion_as_vectors(sample_path("forefinger.bvh"), conversion).motion;
  const sinew::VectorChain rest =
      sinew::rig_vector_chain(sinew::rig_chains(rig).front(), rest_poses(rig), 0);
  const sinew::VectorChain& captured = motion.frames.front().chains.front();
  for (sinew::PoseSpace space : {sinew::PoseSpace::Global, sinew::PoseSpace::LocalRootVector,
                                 sinew::PoseSpace::LocalRootFrame}) {
    CHECK(sinew::chain_differential(rest, captured, space) < 1e-6);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK((rest.vectors[i].pos - captured.vectors[i].pos).norm() < 1e-6);
  }
}

TEST_CASE("a rig offers one chain per end effector, in order, each ending at its own",
          "[rig_chain]") {
  const sinew::Rig rig = sinew::test::two_box_fingers();
  const std::vector<sinew::RigChain> chains = sinew::rig_chains(rig);
  REQUIRE(chains.size() == 2);
  std::vector<std::string> second;
  for (const sinew::RigChainPoint& point : chains[1].points) second.push_back(point.name);
  CHECK(second == std::vector<std::string>{"MCP2", "PIP2", "DIP2", "tip2"});
  CHECK(chains[0].points.back().name == "tip");
  CHECK(rig.bodies[chains[1].root_body].name == "Proximal2");
  CHECK(chains[1].points.back().p_BP_B == rig.end_effectors[1].p_BE_B);
  // The second finger's muscles move the second chain, the first's the first.
  CHECK(sinew::chain_muscles(rig, chains[0]) == std::vector<int>{0, 1});
  CHECK(sinew::chain_muscles(rig, chains[1]) == std::vector<int>{2, 3});
}
