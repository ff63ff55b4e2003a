#include "lib/control/controller.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <catch2/catch.hpp>

#include "lib/control/input_scaling.h"
#include "lib/control/inverse_kinematics.h"
#include "lib/control/muscle_tracker.h"
#include "lib/motion/rig_motion.h"
#include "lib/muscle/muscle_drive.h"
#include "lib/physics/physics_world.h"

#include "error_text.h"
#include "forefinger_sample.h"
#include "formats/motion_input.h"

using namespace sinew;

namespace {

Motion sample_motion() {
  MotionConversion conversion;
  conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  return read_motion_as_vectors(test::sample_path("forefinger.bvh"), conversion).motion;
}

}  // namespace

TEST_CASE("the forefinger's controller is 27-30-8: 1050 genes", "[controller]") {
  const Rig rig = test::forefinger_rig();
  Controller controller = design_controller(rig, {4}, ControllerDesign());
  REQUIRE(controller.parts.size() == 1);
  CHECK(controller.parts[0].network.sizes() == std::vector<int>{27, 30, 8});
  CHECK(controller.gene_count() == 1050);
  CHECK(controller.parts[0].muscles.front() == rig.muscles.front().name);
  CHECK(controller.parts[0].chains == std::vector<int>{0});

  ControllerDesign whole;
  whole.per_finger = false;
  whole.threshold_genes = true;
  whole.hidden = {47};
  CHECK(design_controller(rig, {4}, whole).gene_count() == 27 * 47 + 47 * 8 + 47 + 8);

  std::vector<double> genes(1050);
  for (std::size_t i = 0; i < genes.size(); ++i) genes[i] = static_cast<double>(i);
  controller.set_genes(genes);
  CHECK(controller.genes() == genes);
  CHECK(controller.parts[0].network.layers()[1].weights(0, 1) == 27 * 30 + 1);
  CHECK(test::error_text([&] {
          controller.set_genes({1, 2});
        }) == "the controller has 1050 genes, the chromosome 2");
  CHECK(test::error_text([&] { design_controller(rig, {3}, ControllerDesign()); }) ==
        "chain 0 of the motion has 3 vectors, the rig's 4 (WristJnt to endEffectorPointLocator)");
}

TEST_CASE("the controller reads the window of captured poses and drives its muscles",
          "[controller]") {
  const Rig rig = test::forefinger_rig();
  const Motion motion = sample_motion();
  ControllerDesign design;
  design.hidden = {};  // inputs straight to the outputs
  design.input.lead = 0;
  design.input.recurrent = true;
  Controller controller = design_controller(rig, {4}, design);
  Network& net = controller.parts[0].network;
  REQUIRE(net.sizes() == std::vector<int>{35, 8});
  net.layers()[0].weights(0, 18) = 1;  // muscle 0 reads the first number of frame t
  net.layers()[0].weights(1, 0) = 1;   // muscle 1 that of frame t − 2·spacing
  net.layers()[0].weights(2, 27) = 1;  // muscle 2 muscle 0's previous output

  const ControllerFeatures features = controller_features(controller, motion, rig);
  ControllerActivations source(controller, features, rig, MuscleModel::ViaPoint);
  std::vector<Eigen::Isometry3d> X_WB;
  for (const Body& body : rig.bodies) X_WB.push_back(body.X_WB);
  Eigen::VectorXd a(8), previous(8);
  double f[9];
  for (int t : {0, 1, 100, 101}) {
    source.activations(t, 0, X_WB, a);
    chain_features(motion.frames[t].chains[0], InputKind::PoseVectors, PoseSpace::LocalRootVector,
                   f);
    CHECK(a[0] == Approx(sigmoid(f[0])));
    chain_features(motion.frames[std::max(0, t - 2 * design.input.spacing)].chains[0],
                   InputKind::PoseVectors, PoseSpace::LocalRootVector, f);
    CHECK(a[1] == Approx(sigmoid(f[0])));
    CHECK(a[2] == Approx(sigmoid(t == 0 ? 0.0 : previous[0])));
    CHECK(a[7] == 0.5);  // no weights
    previous = a;
  }
}

TEST_CASE("state feedback reads the simulated pose", "[controller]") {
  const Rig rig = test::forefinger_rig();
  const Motion motion = sample_motion();
  ControllerDesign design;
  design.hidden = {};
  design.input.window = 1;
  design.input.state_feedback = true;
  Controller controller = design_controller(rig, {4}, design);
  REQUIRE(controller.parts[0].network.input_size() == 18);
  controller.parts[0].network.layers()[0].weights(0, 10) = 5;  // the simulated proximal's local y
  const ControllerFeatures features = controller_features(controller, motion, rig);
  ControllerActivations source(controller, features, rig, MuscleModel::ViaPoint);
  std::vector<Eigen::Isometry3d> X_WB;
  for (const Body& body : rig.bodies) X_WB.push_back(body.X_WB);
  Eigen::VectorXd a(8);
  source.activations(0, 0, X_WB, a);
  double f[9];
  chain_features(rig_vector_chain(rig_chains(rig).front(), X_WB, 0), InputKind::PoseVectors,
                 PoseSpace::LocalRootVector, f);
  CHECK(a[0] == Approx(sigmoid(5 * f[1])));
  CHECK(std::abs(f[1]) > 0.01);  // the test reads something
}

TEST_CASE(
    "velocity feedback reads the simulated pose's change, a relative window the capture less it",
    "[controller]") {
  const Rig rig = test::forefinger_rig();
  const Motion motion = sample_motion();
  ControllerDesign design;
  design.hidden = {};
  design.input.window = 1;
  design.input.velocity_feedback = true;
  design.input.relative_window = true;
  Controller controller = design_controller(rig, {4}, design);
  REQUIRE(controller.parts[0].network.input_size() == 18);
  std::vector<Eigen::Isometry3d> X_WB, X_WB_moved;
  for (const Body& body : rig.bodies) X_WB.push_back(body.X_WB);
  const RigChain chain = rig_chains(rig).front();
  const VectorChain rest = rig_vector_chain(chain, X_WB, 0);
  // Everything past the metacarpal turned about the MCP, across the proximal phalanx.
  const Eigen::Vector3d mcp = rest.vectors[1].pos, along = rest.vectors[1].coords.normalized();
  const Eigen::Vector3d across = along.cross(Eigen::Vector3d::UnitX()).normalized();
  const Eigen::Isometry3d turn =
      Eigen::Translation3d(mcp) * Eigen::AngleAxisd(0.3, across) * Eigen::Translation3d(-mcp);
  X_WB_moved = X_WB;
  for (std::size_t b = 1; b < X_WB.size(); ++b) X_WB_moved[b] = turn * X_WB[b];
  const VectorChain moved = rig_vector_chain(chain, X_WB_moved, 0);
  // The number that moves most (the proximal's direction) is what the muscles read.
  const auto feature = [](const VectorChain& chain, int i) {
    double f[9];
    chain_features(chain, InputKind::PoseVectors, PoseSpace::LocalRootVector, f);
    return f[i];
  };
  int i = 0;
  for (int j = 1; j < 9; ++j) {
    if (std::abs(feature(moved, j) - feature(rest, j)) >
        std::abs(feature(moved, i) - feature(rest, i)))
      i = j;
  }
  REQUIRE(std::abs(feature(moved, i) - feature(rest, i)) > 0.01);  // the test reads something
  Network& net = controller.parts[0].network;
  net.layers()[0].weights(0, i) = 5;      // muscle 0: the captured pose less the simulated
  net.layers()[0].weights(1, 9 + i) = 5;  // muscle 1: the simulated pose's change

  const ControllerFeatures features = controller_features(controller, motion, rig);
  ControllerActivations source(controller, features, rig, MuscleModel::ViaPoint);
  Eigen::VectorXd a(8);
  source.activations(0, 0, X_WB, a);
  CHECK(a[0] == Approx(sigmoid(5 * (feature(motion.frames[0].chains[0], i) - feature(rest, i)))));
  CHECK(a[1] == 0.5);  // no change at the first frame
  source.activations(1, 0, X_WB_moved, a);
  CHECK(a[0] == Approx(sigmoid(5 * (feature(motion.frames[1].chains[0], i) - feature(moved, i)))));
  CHECK(a[1] == Approx(sigmoid(5 * (feature(moved, i) - feature(rest, i)))));
  source.activations(2, 0, X_WB_moved, a);  // still: no change
  CHECK(a[1] == Approx(0.5));
}

TEST_CASE("a network file that does not say its wiring gets the thesis's", "[controller]") {
  const Rig rig = test::forefinger_rig();
  Controller unwired = design_controller(rig, {4}, ControllerDesign());
  for (ControllerPart& part : unwired.parts) {
    part.chains.clear();
    part.muscles.clear();
  }
  wire_controller(unwired, rig);
  const ControllerPart& part = unwired.parts[0];
  CHECK(part.chains == std::vector<int>{0});
  CHECK(part.muscles.size() == 8);
  CHECK(part.muscles[6] == "muscleGrp_ABD");
  CHECK(part.input.lead == 0);
  CHECK(part.input.space == PoseSpace::LocalRootVector);
  // it replays the clip
  ControllerSource source(unwired, sample_motion(), rig, MuscleModel::ViaPoint, {});
  std::vector<Eigen::Isometry3d> X_WB;
  for (const Body& body : rig.bodies) X_WB.push_back(body.X_WB);
  Eigen::VectorXd a(8);
  source.activations(3, 0.1, X_WB, a);
  CHECK(a == Eigen::VectorXd::Constant(8, 0.5));  // all weights 0

  Controller small;
  small.parts.emplace_back();
  small.parts.back().network = Network({3, 5, 3});
  CHECK(test::error_text([&] { wire_controller(small, rig); }) ==
        "network 1 has 3 outputs, and the file does not say which muscles they drive (no "
        "<inputmodel>); the rig offers 8");
}

TEST_CASE("standardised inputs have mean 0 and deviation 1 over the training frames",
          "[controller]") {
  const Rig rig = test::forefinger_rig();
  const Motion motion = sample_motion();
  ControllerDesign design;
  design.input.state_feedback = true;
  design.input.recurrent = true;
  Controller controller = design_controller(rig, {4}, design);
  standardize_inputs(controller, {motion}, rig);
  const Network& net = controller.parts[0].network;
  REQUIRE(net.input_size() == 4 * 9 + 8);
  const ControllerFeatures features = controller_features(controller, motion, rig);
  const double frames = static_cast<double>(motion.frames.size());
  for (int slot = 0; slot < 4; ++slot) {  // the window's three frames and the simulated pose
    for (int i = 0; i < 9; ++i) {
      const int j = slot * 9 + i;
      double sum = 0, squares = 0;
      for (const Eigen::VectorXd& x : features.captured[0]) {
        const double scaled = net.input_weights()[j] * x[i] - net.input_thresholds()[j];
        sum += scaled;
        squares += scaled * scaled;
      }
      const double mean = sum / frames, deviation = std::sqrt(squares / frames - mean * mean);
      CHECK(std::abs(mean) < 1e-9);
      CHECK(deviation == Approx(1));  // every input of the sample moves by more than the floor
    }
  }
  for (int j = 36; j < 44; ++j) {  // the previous outputs pass unscaled
    CHECK(net.input_weights()[j] == 1);
    CHECK(net.input_thresholds()[j] == 0);
  }
}

TEST_CASE("the pose's change and a relative window are scaled by the captured pose's change",
          "[controller]") {
  const Rig rig = test::forefinger_rig();
  const Motion motion = sample_motion();
  ControllerDesign design;
  design.input.window = 2;
  design.input.state_feedback = true;
  design.input.velocity_feedback = true;
  design.input.relative_window = true;
  Controller controller = design_controller(rig, {4}, design);
  standardize_inputs(controller, {motion}, rig);
  const Network& net = controller.parts[0].network;
  REQUIRE(net.input_size() == 4 * 9);
  const ControllerFeatures features = controller_features(controller, motion, rig);
  const std::vector<Eigen::VectorXd>& x = features.captured[0];
  const double changes = static_cast<double>(x.size() - 1);
  for (int i = 0; i < 9; ++i) {
    double sum = 0, squares = 0, pose = 0;
    for (std::size_t f = 1; f < x.size(); ++f) {
      const double change = x[f][i] - x[f - 1][i];
      sum += change;
      squares += change * change;
    }
    for (const Eigen::VectorXd& frame : x) pose += frame[i];
    const double mean = sum / changes;
    const double w =
        1 / std::max(std::sqrt(squares / changes - mean * mean), kInputDeviationFloor / 10);
    for (int slot : {0, 1}) {  // the relative window: the change's scale, centred on the capture
      CHECK(net.input_weights()[slot * 9 + i] == Approx(w));
      CHECK(net.input_thresholds()[slot * 9 + i] == 0);
    }
    // the simulated pose as the pose, its change as the captured change
    CHECK(net.input_thresholds()[18 + i] ==
          Approx(pose / static_cast<double>(x.size()) * net.input_weights()[18 + i]));
    CHECK(net.input_weights()[27 + i] == Approx(w));
    CHECK(net.input_thresholds()[27 + i] == Approx(mean * w));
  }
}

TEST_CASE("an input that never moves is centred, and scaled by the floor", "[controller]") {
  const Rig rig = test::forefinger_rig();
  Motion still = sample_motion();
  still.frames.resize(1);
  still.frames.resize(5, still.frames.front());
  Controller controller = design_controller(rig, {4}, ControllerDesign());
  standardize_inputs(controller, {still}, rig);
  const Network& net = controller.parts[0].network;
  const Eigen::VectorXd x = controller_features(controller, still, rig).captured[0].front();
  for (int j = 0; j < 27; ++j) {
    CHECK(net.input_weights()[j] == Approx(1 / kInputDeviationFloor));
    CHECK(net.input_weights()[j] * x[j % 9] - net.input_thresholds()[j] == Approx(0).margin(1e-12));
  }
}

TEST_CASE(
    "controllers merged: each one's chains follow the chains of those before it, muscles by name",
    "[controller]") {
  const Rig rig = test::forefinger_rig();
  Controller first = design_controller(rig, {4}, ControllerDesign());
  Controller second = first;
  second.parts[0].muscles = {"a", "b", "c", "d", "e", "f", "g", "h"};
  Controller third = second;
  third.parts.push_back(third.parts[0]);
  third.parts[0].muscles = {"i"};
  third.parts[1].chains = {1};
  third.parts[1].muscles = {"j"};
  const Controller merged =
      merge_controllers({first, second, third}, {{"1.net", 0}, {"2.net", 0}, {"3.net", 0}});
  REQUIRE(merged.parts.size() == 4);
  CHECK(merged.parts[0].chains == std::vector<int>{0});
  CHECK(merged.parts[1].chains == std::vector<int>{1});
  CHECK(merged.parts[2].chains ==
        std::vector<int>{2});  // the third file reads its chains 0 and 1 ...
  CHECK(merged.parts[3].chains == std::vector<int>{3});  // ... as the motion's 2 and 3
  CHECK(merged.parts[1].muscles == second.parts[0].muscles);
  CHECK(merged.gene_count() == first.gene_count() + second.gene_count() + third.gene_count());
  // One file alone is itself.
  CHECK(merge_controllers({first}, {{"1.net", 0}}).genes() == first.genes());
  CHECK(test::error_text([&] {
          merge_controllers({first, second, first}, {{"1.net", 0}, {"2.net", 0}, {"3.net", 0}});
        }) ==
        "3.net: muscle muscleGrp_distalEXT is driven by 1.net too: each muscle may be driven by "
        "one network file only");
}

TEST_CASE("acceleration outputs become activations through static optimisation", "[controller]") {
  const Rig rig = test::forefinger_rig();
  const Motion motion = sample_motion();
  ControllerDesign design;
  design.output = ControllerOutput::Accelerations;
  design.acceleration_range = 100;
  Controller controller = design_controller(rig, {4}, design);
  ControllerPart& part = controller.parts[0];
  CHECK(part.coordinates == std::vector<std::string>{"MCPJnt.abduction", "MCPJnt.flexion",
                                                     "PIPJnt.flexion", "DIPJnt.flexion"});
  CHECK(part.network.sizes() == std::vector<int>{27, 30, 4});
  CHECK(part.muscles.size() == 8);
  part.network.layers()[1].thresholds[1] = -2;  // MCP flexion: 100·(2·S(2) − 1) rad/s²

  const ControllerFeatures features = controller_features(controller, motion, rig);
  ControllerActivations source(controller, features, rig, MuscleModel::ViaPoint);
  std::vector<Eigen::Isometry3d> X_WB;
  for (const Body& body : rig.bodies) X_WB.push_back(body.X_WB);
  Eigen::VectorXd a(8), expected(8);
  CHECK(test::error_text([&] { source.activations(0, 0, X_WB, a); }) ==
        "a controller of acceleration outputs needs the replay's world (start)");

  const std::unique_ptr<PhysicsWorld> world = make_physics_world(rig, PhysicsOptions());
  const MuscleDrive drive(rig, MuscleDriveSettings());
  source.start(*world, drive);
  source.activations(0, 0, X_WB, a);
  StaticOptimization muscles(rig, MuscleModel::ViaPoint, default_torque_weight);
  muscles.start(*world, drive);
  Eigen::VectorXd qacc = Eigen::VectorXd::Zero(4);
  qacc[1] = 100 * (2 * sigmoid(2) - 1);
  muscles.solve(qacc, 0, X_WB, {}, expected);
  CHECK(a == expected);
  CHECK(a[5] > 0.01);  // the proximal flexor pulls

  Controller mixed = controller;
  mixed.parts.push_back(design_controller(rig, {4}, ControllerDesign()).parts[0]);
  CHECK(test::error_text(
            [&] { ControllerActivations(mixed, features, rig, MuscleModel::ViaPoint); }) ==
        "the controller's networks give activations and accelerations both: every one must "
        "give the same");
}

TEST_CASE("joint-coordinate inputs read the capture on the rig and the simulated joints",
          "[controller]") {
  const Rig rig = test::forefinger_rig();
  const Motion motion = sample_motion();
  ControllerDesign design;
  design.input.kind = InputKind::JointCoordinates;
  design.input.window = 2;
  design.input.spacing = 1;
  design.input.relative_window = true;
  design.input.velocity_feedback = true;
  design.hidden = {};
  const Controller controller = design_controller(rig, {4}, design);
  const ControllerPart& part = controller.parts[0];
  CHECK(part.coordinates == std::vector<std::string>{"MCPJnt.abduction", "MCPJnt.flexion",
                                                     "PIPJnt.flexion", "DIPJnt.flexion"});
  CHECK(part.network.sizes() == std::vector<int>{12, 8});  // 2 slots and the velocity, 4 each

  // The captured coordinates: the rig fitted to the capture, smoothed as the tracker's.
  const ControllerFeatures features = controller_features(controller, motion, rig);
  const double frame_time = frame_time_or_default(motion.frame_time);
  const std::vector<SmoothingSpline> curves = captured_coordinate_curves(
      rig, fit_rig_to_capture(rig, motion, end_effector_chains(rig), "the motion"), frame_time,
      TrackerSettings().cutoff_hz);
  for (int f : {0, 100}) {
    for (int i = 0; i < 4; ++i)
      CHECK(features.captured[0][f][i] == curves[i].value(f * frame_time));
  }
  CHECK(std::abs(features.captured[0][100][2]) > 0.1);  // the PIP bends there

  // The simulated ones from the world: at rest, 0, so the relative window is the capture.
  ControllerActivations source(controller, features, rig, MuscleModel::ViaPoint);
  std::vector<Eigen::Isometry3d> X_WB;
  for (const Body& body : rig.bodies) X_WB.push_back(body.X_WB);
  Eigen::VectorXd a(8);
  CHECK(test::error_text([&] { source.activations(0, 0, X_WB, a); }) ==
        "a network reading the simulated joint coordinates needs the replay's world");
  const std::unique_ptr<PhysicsWorld> world = make_physics_world(rig, PhysicsOptions());
  const MuscleDrive drive(rig, MuscleDriveSettings());
  source.start(*world, drive);
  source.activations(100, 0, X_WB, a);
  const Eigen::VectorXd& x = source.inputs()[0];
  CHECK(x.segment(0, 4) == features.captured[0][99]);
  CHECK(x.segment(4, 4) == features.captured[0][100]);
  CHECK(x.segment(8, 4) == Eigen::VectorXd::Zero(4));  // no change since the frame before
}
