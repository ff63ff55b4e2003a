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
// the activations being sigmoid(x), from all activations at 0.5, then polished to convergence
// by a local search from the best (NLopt's Subplex, derivative-free; at most `polish`
// evaluations more, 0: none). Its seed is the problem's own, not the training's: the baseline is
// one property of the rig and clips, the same whatever seed a training is run with (seeds 1-3
// once gave 18.6, 20.1 and 26.5 mm on one clip from the search alone).
ConstantBaseline best_constant_activations(TrainingProblem& problem, int generations,
                                           int population, int threads, int polish = 400);

}  // namespace sinew
