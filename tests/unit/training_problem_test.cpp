#include "lib/training/training_problem.h"

#include <catch2/catch.hpp>

#include "error_text.h"
#include "forefinger_sample.h"
#include "formats/motion_input.h"
#include "lib/evolution/genetic_algorithm.h"
#include "lib/simulation/base_motion.h"
#include "lib/simulation/simulate.h"
#include "lib/training/constant_baseline.h"
#include "lib/training/tracking_error.h"

using namespace sinew;

namespace {

// The sample's first `frames` frames.
Motion sample_clip(int frames) {
  MotionConversion conversion;
  conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  conversion.options.last_frame = frames;
  return read_motion_as_vectors(test::sample_path("forefinger.bvh"), conversion).motion;
}

}  // namespace

TEST_CASE("the clips say the local frame and the chains", "[training_problem]") {
  Motion clip = sample_clip(5);
  CHECK(supported_pose_space({clip}) == PoseSpace::LocalRootFrame);
  CHECK(chain_vector_counts({clip, clip}) == std::vector<int>{4});
  Motion plain = clip;
  plain.frames[3].chains[0].R_WR.reset();
  CHECK(supported_pose_space({clip, plain}) == PoseSpace::LocalRootVector);
  plain.frames[0].chains[0].vectors.pop_back();
  CHECK(test::error_text([&] {
          chain_vector_counts({clip, plain});
        }) == "training clip 2 has other chains than the first (chains and vectors differ)");
}

TEST_CASE("an evaluation replays the clip through the controller and scores it",
          "[training_problem]") {
  const Rig rig = test::forefinger_rig();
  const Motion clip = sample_clip(20);
  const Controller controller = design_controller(rig, {4}, ControllerDesign());
  TrainingProblem problem(rig, controller, {clip, clip}, TrainingOptions(), 2);
  CHECK(problem.gene_count() == 1050);
  CHECK(problem.steps_per_evaluation() == 2 * 19 * PhysicsOptions().substeps);

  const std::vector<double> genes = initial_population(1, 1050, 0.5, 0.1, 3).front().genes;
  const ClipOutcome outcome = problem.run(genes, 0, 1);
  REQUIRE_FALSE(outcome.blew_up);
  CHECK(outcome.chains.size() == 20);
  CHECK(outcome.replay.activations.size() == 20);
  const ObjectiveTerms terms = problem.objective(0).terms(outcome.chains);
  CHECK(outcome.terms.pose == terms.pose);
  CHECK(outcome.terms.pose > 0);
  // the frame starts at the rig's rest pose, which is the clip's first
  CHECK(chain_differential(outcome.chains[0][0], clip.frames[0].chains[0],
                           PoseSpace::LocalRootFrame) < 1e-6);

  // the same chromosome on any worker, and twice: the same fitness; two equal clips: their mean
  const Evaluation on_0 = problem.evaluate(genes, 0);
  const Evaluation on_1 = problem.evaluate(genes, 1);
  CHECK(on_0.fitness == on_1.fitness);
  CHECK(on_0.terms == on_1.terms);
  CHECK(on_0.fitness == Approx(-problem.objective(0).error(outcome.terms)));
  CHECK(on_0.terms[0] == Approx(outcome.terms.pose));
}

TEST_CASE("a replay that blows up scores the objective's bounds", "[training_problem]") {
  const Rig rig = test::forefinger_rig();
  const Motion clip = sample_clip(10);
  TrainingOptions options;
  options.drive.force = 1e7;  // newtons: no joint limit holds
  options.physics.substeps = 1;
  TrainingProblem problem(rig, design_controller(rig, {4}, ControllerDesign()), {clip}, options, 1);
  ConstantActivations flex(Eigen::VectorXd::Constant(8, 1.0));
  const ClipOutcome outcome = problem.run(flex, 0);
  CHECK(outcome.blew_up);
  CHECK(outcome.failure.find("blew up") != std::string::npos);
  CHECK(outcome.terms.pose == problem.objective(0).failure_terms().pose);
}

TEST_CASE("the best constant activations beat holding still", "[training_problem]") {
  const Rig rig = test::forefinger_rig();
  const Motion clip = sample_clip(40);  // the finger flexes
  TrainingProblem problem(rig, design_controller(rig, {4}, ControllerDesign()), {clip},
                          TrainingOptions(), 2);
  const ConstantBaseline best = best_constant_activations(problem, 6, 8, 2);
  REQUIRE(best.activations.size() == 8);
  const Evaluation zero = problem.evaluate_source(
      [](int) { return std::make_unique<ConstantActivations>(Eigen::VectorXd::Zero(8)); }, 0);
  CHECK(best.evaluation.fitness > zero.fitness);
  CHECK(best.activations.minCoeff() >= 0);
  CHECK(best.activations.maxCoeff() <= 1);
}

TEST_CASE("tracking error: bends in degrees and the fingertip in mm", "[training_problem]") {
  const VectorChain straight = make_vector_chain(0, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}, "a");
  const VectorChain bent = make_vector_chain(0, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {}, "b");
  CHECK(chain_bends(straight) == std::vector<double>{0});
  CHECK(chain_bends(bent)[0] == Approx(std::acos(-1.0) / 2));

  Motion captured;
  captured.frames.resize(3);
  for (MotionFrame& frame : captured.frames) frame.chains = {straight};
  std::vector<std::vector<VectorChain>> simulated = {{straight}, {bent}, {straight}};
  const TrackingError error = tracking_error(captured, simulated);
  REQUIRE(error.joint_rms_degrees.size() == 1);
  CHECK(error.joint_rms_degrees[0] ==
        Approx(90 / std::sqrt(2.0)));  // 90° in one of the two frames after the first
  // the tip 1.414 m off in one frame of two
  CHECK(error.fingertip_rms_mm == Approx(1000 * std::sqrt(2.0 / 2)));
}

TEST_CASE("simulate with the trained controller replays exactly what training scored",
          "[training_problem]") {
  const Rig rig = test::forefinger_rig();
  const Motion clip = sample_clip(25);
  Controller controller = design_controller(rig, {4}, ControllerDesign());
  TrainingProblem problem(rig, controller, {clip}, TrainingOptions(), 1);
  const std::vector<double> genes = initial_population(1, 1050, 1, 0.5, 9).front().genes;
  const ClipOutcome trained = problem.run(genes, 0);

  controller.set_genes(genes);
  ControllerSource source(controller, clip, rig, problem.options().drive.model,
                          problem.base_poses(0));
  SimulateSettings settings;
  settings.physics = problem.options().physics;
  settings.frames = static_cast<int>(clip.frames.size());
  settings.base_poses = base_poses_from_motion(rig, clip);
  const Replay replayed = simulate(rig, source, settings);
  REQUIRE(replayed.X_WB.size() == trained.replay.X_WB.size());
  for (std::size_t f = 0; f < replayed.X_WB.size(); ++f) {
    CHECK(replayed.activations[f] == trained.replay.activations[f]);
    CHECK(replayed.X_WB[f].back().matrix() == trained.replay.X_WB[f].back().matrix());
  }
}

TEST_CASE("a clip that starts bent is replayed from its first pose, or from rest",
          "[training_problem]") {
  const Rig rig = test::forefinger_rig();
  Motion clip = sample_clip(40);
  clip.frames.erase(clip.frames.begin(), clip.frames.begin() + 25);  // the finger half flexed
  const Controller controller = design_controller(rig, {4}, ControllerDesign());
  const std::vector<double> genes = initial_population(1, 1050, 0.5, 0.1, 3).front().genes;
  TrainingProblem captured(rig, controller, {clip}, TrainingOptions(), 1);
  const ClipOutcome from_clip = captured.run(genes, 0);
  REQUIRE_FALSE(from_clip.blew_up);
  CHECK(chain_differential(from_clip.chains[0][0], clip.frames[0].chains[0],
                           PoseSpace::LocalRootFrame) < 1e-6);

  TrainingOptions options;
  options.start = StartPose::Rest;
  TrainingProblem rest(rig, controller, {clip}, options, 1);
  const ClipOutcome from_rest = rest.run(genes, 0);
  REQUIRE_FALSE(from_rest.blew_up);
  CHECK(chain_differential(from_rest.chains[0][0], clip.frames[0].chains[0],
                           PoseSpace::LocalRootFrame) > 0.1);
  CHECK(from_clip.terms.pose < from_rest.terms.pose);
}
