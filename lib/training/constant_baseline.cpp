#include "lib/training/constant_baseline.h"

#include <functional>

#include <nlopt.h>

#include "lib/control/network.h"
#include "lib/core/error.h"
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
                                           int population, int threads, int polish) {
  EvolutionSettings settings;
  settings.optimizer = OptimizerKind::CmaEs;
  settings.population = population;
  settings.seed = 1;
  settings.init_range = 0;
  settings.init_sigma = 2;
  const int muscles = static_cast<int>(problem.rig().muscles.size());
  Evolution evolution(settings, muscles);
  ExitCriteria exit;
  exit.generations = generations;
  const auto evaluate = [&problem](const std::vector<double>& x, int worker) {
    return problem.evaluate_source(
        [&](int) { return std::make_unique<ConstantActivations>(squashed(x)); }, worker);
  };
  evolution.run(exit, evaluate, threads);
  Individual best = *evolution.state().best;
  if (polish > 0) {
    struct Polish {
      const std::function<Evaluation(const std::vector<double>&, int)> score;
      Individual& best;
    } data{evaluate, best};
    nlopt_opt opt = nlopt_create(NLOPT_LN_SBPLX, static_cast<unsigned>(muscles));
    if (!opt) throw Error("NLopt: cannot make a Subplex optimiser");
    nlopt_set_max_objective(
        opt,
        [](unsigned n, const double* x, double*, void* data) {
          Polish& p = *static_cast<Polish*>(data);
          const std::vector<double> genes(x, x + n);
          const Evaluation evaluation = p.score(genes, 0);
          if (evaluation.fitness > p.best.evaluation.fitness) {
            p.best.genes = genes;
            p.best.evaluation = evaluation;
          }
          return evaluation.fitness;
        },
        &data);
    nlopt_set_maxeval(opt, polish);
    nlopt_set_xtol_abs1(opt, 1e-4);
    nlopt_set_initial_step1(opt, 0.5);
    std::vector<double> x = best.genes;
    double fitness = 0;
    nlopt_optimize(opt, x.data(), &fitness);  // whatever it stops on, `best` holds the best seen
    nlopt_destroy(opt);
  }
  return {squashed(best.genes), best.evaluation};
}

}  // namespace sinew
