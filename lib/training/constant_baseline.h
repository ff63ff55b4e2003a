#pragma once
// The best constant-activation controller: the muscle activations, held over the whole clip,
// that score best on the training objective. The baseline a trained network has to beat: a
// network that learned nothing about the motion can at best hold such a pose.

#include <cstdint>

#include <Eigen/Core>

#include "lib/evolution/individual.h"
#include "lib/training/training_problem.h"

namespace sinew {

struct ConstantBaseline {
  Eigen::VectorXd activations;  // one per muscle of the rig, in [0, 1]
  Evaluation evaluation;
};

// Searched by CMA-ES (population `population`, `generations` generations) over x ∈ ℝ^#muscles,
// the activations being sigmoid(x), from all activations at 0.5.
ConstantBaseline best_constant_activations(TrainingProblem& problem, int generations,
                                           int population, std::uint64_t seed, int threads);

}  // namespace sinew
