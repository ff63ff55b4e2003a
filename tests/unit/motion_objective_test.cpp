#include "lib/objectives/motion_objective.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "forefinger_sample.h"
#include "formats/motion_input.h"

using namespace sinew;

namespace {

const double kPi = std::acos(-1.0);

Motion sample_motion() {
  MotionConversion conversion;
  conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  return read_motion_as_vectors(test::sample_path("forefinger.bvh"), conversion).motion;
}

std::vector<std::vector<VectorChain>> chains_of(const Motion& motion) {
  std::vector<std::vector<VectorChain>> out;
  for (const MotionFrame& frame : motion.frames) out.push_back(frame.chains);
  return out;
}

}  // namespace

TEST_CASE("the pose error is eq. 5.24 over the vectors after the root", "[motion_objective]") {
  const std::vector<Eigen::Vector3d> a = {{0, kPi / 2, kPi / 2}, {1, 1, 1}};
  const std::vector<Eigen::Vector3d> b = {{0.1, kPi / 2 - 0.05, kPi / 2}, {1, 1.2, 0.9}};
  // ε_prime: 0.1 and 0.2; RMS √((0.01 + 0.04) / 2)
  CHECK(pose_error(a, b) == Approx(std::sqrt(0.025)));
}

TEST_CASE("the end-effector error, eq. 5.30-5.32", "[motion_objective]") {
  // half the reach each: ξ_mag = 0; x against y: ξ_dir = π/2
  CHECK(end_effector_error({1, 0, 0}, 2, {0, 2, 0}, 4) == Approx(kPi / 2));
  // same direction, 0.5 against 0.75 of the reach
  CHECK(end_effector_error({1, 1, 0}, std::sqrt(8.0), {3, 3, 0}, 4 * std::sqrt(2.0)) ==
        Approx(0.25));
}

TEST_CASE("movement (eq. 5.34) and the variety penalty", "[motion_objective]") {
  const std::vector<std::vector<Eigen::Vector3d>> angles = {
      {{0, 1, 1}}, {{0.1, 1, 1}}, {{0.3, 1, 1}}};
  CHECK(mean_movement(angles, 1) == Approx(0.15));  // (0.1 + 0.2) / 2
  CHECK(mean_movement(angles, 2) == Approx(0.3));
  CHECK(mean_movement(angles, 3) == 0);
  CHECK(variety_penalty(0.3, 0.1) == Approx(0.2));
  CHECK(variety_penalty(0.1, 0.3) == 0);
}

TEST_CASE("the captured motion itself scores best", "[motion_objective]") {
  const Motion motion = sample_motion();
  ObjectiveSettings settings;
  settings.weights = {1, 1, 1, 0.1};
  const MotionObjective objective(motion, settings, 1.0 / 30);
  const ObjectiveTerms same = objective.terms(chains_of(motion));
  CHECK(same.pose < 1e-12);
  CHECK(same.end_effector < 1e-12);
  CHECK(same.variety == 0);
  CHECK(same.velocity < 1e-9);
  CHECK(objective.error(same) < 1e-9);

  // the same motion three frames late: worse, not much
  std::vector<std::vector<VectorChain>> late = chains_of(motion);
  late.insert(late.begin(), 3, late.front());
  late.resize(motion.frames.size());
  const ObjectiveTerms delayed = objective.terms(late);
  CHECK(objective.error(delayed) > 1e-3);
  CHECK(delayed.variety < 0.01);

  // a controller that holds the first pose
  const std::vector<std::vector<VectorChain>> held(motion.frames.size(),
                                                   motion.frames.front().chains);
  const ObjectiveTerms still = objective.terms(held);
  CHECK(still.variety > 0.01);
  CHECK(still.pose > delayed.pose);
  CHECK(objective.error(still) > objective.error(delayed));
  // which is what the penalty charges: all the captured motion's movement
  CHECK(still.variety == Approx(objective.failure_terms().variety));
  CHECK(objective.error(objective.failure_terms()) > objective.error(still));
}

TEST_CASE("the objective wants the same frames and chains", "[motion_objective]") {
  const Motion motion = sample_motion();
  const MotionObjective objective(motion, ObjectiveSettings(), 1.0 / 30);
  std::vector<std::vector<VectorChain>> chains = chains_of(motion);
  chains.pop_back();
  CHECK_THROWS_WITH(objective.terms(chains),
                    "the simulated motion has 307 frames, the captured one 308");
}
