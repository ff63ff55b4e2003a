#include "lib/control/start_pose.h"

#include <catch2/catch.hpp>

#include "error_text.h"
#include "forefinger_sample.h"
#include "lib/control/rig_chain.h"
#include "lib/motion/pose_differential.h"
#include "lib/physics/physics_world.h"
#include "lib/rig/forward_kinematics.h"
#include "test_rigs.h"

using namespace sinew;

namespace {

const double kDegree = 3.14159265358979323846 / 180;

// The forefinger's chain at coordinates q (abduction, MCP, PIP, DIP), its root at X_W_root.
MotionFrame frame_at(const Rig& rig, const Eigen::Vector4d& q, const Eigen::Isometry3d& X_W_root) {
  JointCoordinates joint_q = rest_coordinates(rig);
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    joint_q[coordinates[i].joint][coordinates[i].axis] = q[static_cast<Eigen::Index>(i)];
  }
  MotionFrame frame;
  frame.chains.push_back(rig_vector_chain(rig_chains(rig).front(),
                                          forward_kinematics(rig, joint_q, X_W_root).X_WB, 0));
  return frame;
}

}  // namespace

TEST_CASE("the start pose is the joint angles of the clip's first frame", "[start_pose]") {
  const Rig rig = test::forefinger_rig();
  REQUIRE(joint_coordinates(rig).size() == 4);
  const Eigen::Vector4d q(-8 * kDegree, 50 * kDegree, 70 * kDegree, 40 * kDegree);
  CHECK((matching_coordinates(rig, frame_at(rig, q, rig.bodies.front().X_WB)) - q)
            .lpNorm<Eigen::Infinity>() < 1e-8);

  // compared in the chain's own frame: the base's pose does not matter
  Eigen::Isometry3d X_W_root = rig.bodies.front().X_WB;
  X_W_root.prerotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  X_W_root.pretranslate(Eigen::Vector3d(0.1, -0.2, 0.3));
  CHECK((matching_coordinates(rig, frame_at(rig, q, X_W_root)) - q).lpNorm<Eigen::Infinity>() <
        1e-8);

  // without a root frame, in the root vector's
  MotionFrame plain = frame_at(rig, q, rig.bodies.front().X_WB);
  plain.chains[0].R_WR.reset();
  CHECK((matching_coordinates(rig, plain) - q).lpNorm<Eigen::Infinity>() < 1e-8);
}

TEST_CASE("the start pose at rest is exactly the rest pose, and stays within the limits",
          "[start_pose]") {
  const Rig rig = test::forefinger_rig();
  CHECK(matching_coordinates(rig, frame_at(rig, Eigen::Vector4d::Zero(),
                                           rig.bodies.front().X_WB)) == Eigen::VectorXd::Zero(4));
  // a PIP bent past its limit of 110° starts at the limit; the MCP, the nearest joint free to
  // move, bends further to make up for some of it
  const Eigen::Vector4d past(0, 30 * kDegree, 125 * kDegree, 20 * kDegree);
  const Eigen::VectorXd q = matching_coordinates(rig, frame_at(rig, past, rig.bodies.front().X_WB));
  CHECK(q[2] == Approx(110 * kDegree).margin(1e-9));
  CHECK(q[1] > 30 * kDegree);
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const JointAxis& axis = rig.joints[coordinates[i].joint].axes[coordinates[i].axis];
    CHECK(q[static_cast<Eigen::Index>(i)] >= axis.lower);
    CHECK(q[static_cast<Eigen::Index>(i)] <= axis.upper);
  }
}

TEST_CASE("a chain of its root vector alone says nothing of the pose; other chains must fit",
          "[start_pose]") {
  const Rig rig = test::forefinger_rig();
  MotionFrame frame =
      frame_at(rig, Eigen::Vector4d(0, 40 * kDegree, 0, 0), rig.bodies.front().X_WB);
  MotionFrame base_only = frame;
  base_only.chains[0].vectors.resize(1);
  CHECK(matching_coordinates(rig, base_only) == Eigen::VectorXd::Zero(4));
  frame.chains[0].vectors.pop_back();
  CHECK(test::error_text([&] { matching_coordinates(rig, frame); }) ==
        "chain 1 of the motion has 3 vectors, the rig's 4: it cannot give the rig's pose");
  CHECK(test::error_text([&] { matching_coordinates(rig, MotionFrame{}); }) ==
        "the motion's frame 1 has 0 chain(s), the rig 1");
}

TEST_CASE("a world set to joint coordinates stands there at rest", "[start_pose]") {
  const Rig rig = test::forefinger_rig();
  const auto world = make_physics_world(rig, PhysicsOptions());
  const Eigen::Vector4d q(5 * kDegree, 40 * kDegree, 60 * kDegree, 30 * kDegree);
  world->step();
  world->set_joint_positions(q);
  CHECK(world->joint_positions() == Eigen::VectorXd(q));
  CHECK(world->joint_velocities() == Eigen::VectorXd::Zero(4));
  // the bodies are where forward kinematics puts them
  const MotionFrame expected = frame_at(rig, q, rig.bodies.front().X_WB);
  std::vector<Eigen::Isometry3d> X_WB;
  world->body_poses(X_WB);
  const VectorChain simulated = rig_vector_chain(rig_chains(rig).front(), X_WB, 0);
  CHECK(chain_differential(simulated, expected.chains[0], PoseSpace::LocalRootFrame) < 1e-9);
  CHECK(test::error_text([&] { world->set_joint_positions(Eigen::VectorXd::Zero(3)); }) ==
        "the rig has 4 joint coordinates, not 3");
}

TEST_CASE("fingers that share no joint start each as it would alone", "[start_pose]") {
  const Rig alone = test::box_finger();
  const Rig both = test::two_box_fingers();
  // The first finger bent one way, the second another (the second past the DIP's 90° limit).
  JointCoordinates q = rest_coordinates(both);
  const std::vector<double> angles = {0.3, 0.5, 0.2, 0.6, 0.1, 2.0};
  for (std::size_t j = 0; j < 6; ++j) q[j][0] = angles[j];
  const RigPose pose = forward_kinematics(both, q);
  const std::vector<RigChain> chains = rig_chains(both);
  MotionFrame frame, first, second;
  for (std::size_t c = 0; c < 2; ++c)
    frame.chains.push_back(rig_vector_chain(chains[c], pose.X_WB, static_cast<int>(c)));
  first.chains = {frame.chains[0]};
  second.chains = {frame.chains[1]};
  const Eigen::VectorXd fitted = matching_coordinates(both, frame);
  REQUIRE(fitted.size() == 6);
  // Each finger's coordinates are exactly those its chain alone gives, in a rig of that finger.
  CHECK(fitted.head(3) == matching_coordinates(alone, first));
  // The chains start at the MCP, so in their root's frame only the PIP and DIP show.
  CHECK(fitted[1] == Approx(0.5).margin(1e-6));
  CHECK(fitted[2] == Approx(0.2).margin(1e-6));
  Rig second_alone = both;  // the second finger's end effector alone
  second_alone.end_effectors.erase(second_alone.end_effectors.begin());
  const Eigen::VectorXd second_fit = matching_coordinates(second_alone, second);
  CHECK(fitted.tail(3) == second_fit.tail(3));
  CHECK(fitted[5] == Approx(M_PI / 2));  // held at its limit
}
