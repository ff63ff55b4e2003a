#include "lib/training/constant_baseline.h"

#include "lib/control/network.h"
#include "lib/evolution/evolution.h"

namespace sinew {
namespace {

Eigen::VectorXd squashed(const std::vector<double>& x) {
  Eigen::VectorXd a(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) a[static_cast<Eigen::Index>(i)] = sigmoid(x[i]);
  return a;
}

}  // namespace

ConstantBaseline best_constant_activations(TrainingProblem& problem, int generations,
                                           int population, std::uint64_t seed, int threads) {
  EvolutionSettings settings;
  settings.optimizer = OptimizerKind::CmaEs;
  settings.population = population;
  settings.seed = seed;
  settings.init_range = 0;
  settings.init_sigma = 2;
  Evolution evolution(settings, static_cast<int>(problem.rig().muscles.size()));
  ExitCriteria exit;
  exit.generations = generations;
  evolution.run(
      exit,
      [&](const std::vector<double>& x, int worker) {
        return problem.evaluate_source(
            [&](int) { return std::make_unique<ConstantActivations>(squashed(x)); }, worker);
      },
      threads);
  const Individual& best = *evolution.state().best;
  return {squashed(best.genes), best.evaluation};
}

}  // namespace sinew
