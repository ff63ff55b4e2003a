#include "lib/training/teacher.h"

#include <catch2/catch.hpp>

#include "forefinger_sample.h"
#include "formats/motion_input.h"
#include "lib/control/input_scaling.h"

using namespace sinew;

TEST_CASE("the tracker teaches a network to follow the clip better than untaught genes",
          "[teacher]") {
  const Rig rig = test::forefinger_rig();
  MotionConversion conversion;
  conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  conversion.options.first_frame = 30;
  conversion.options.last_frame = 90;
  const Motion clip =
      read_motion_as_vectors(test::sample_path("forefinger.bvh"), conversion).motion;
  ControllerDesign design;
  design.hidden = {8};
  design.threshold_genes = true;
  design.input.state_feedback = true;
  design.input.space = PoseSpace::LocalRootFrame;
  Controller controller = design_controller(rig, {4}, design);
  standardize_inputs(controller, {clip}, rig);
  TrainingOptions options;
  options.objective.space = design.input.space;
  TrainingProblem problem(rig, controller, {clip}, options, 1);
  TeacherSettings settings;
  settings.rounds = 2;
  const Teaching teaching = teach_controller(problem, settings);
  REQUIRE(teaching.rounds.size() == 3);
  CHECK(teaching.rounds[0].samples == static_cast<int>(clip.frames.size()));
  CHECK(teaching.rounds[2].samples == 3 * static_cast<int>(clip.frames.size()));
  const double taught = problem.run(teaching.genes, 0).terms.pose;
  const double untaught =
      problem.run(std::vector<double>(teaching.genes.size(), 0.0), 0).terms.pose;
  CHECK(taught < 0.5 * untaught);
  // The same teaching again, bit for bit.
  CHECK(teach_controller(problem, settings).genes == teaching.genes);
  // Noisy rollouts: three per clip and round, two of them with noise, labelled as well.
  TeacherSettings noisy = settings;
  noisy.rollouts = 3;
  noisy.noise = 0.1;
  const Teaching spread = teach_controller(problem, noisy);
  CHECK(spread.rounds[2].samples == (1 + 2 * 3) * static_cast<int>(clip.frames.size()));
  CHECK(spread.genes != teaching.genes);
  CHECK(teach_controller(problem, noisy).genes == spread.genes);
}
