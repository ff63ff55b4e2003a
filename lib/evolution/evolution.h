#pragma once
// A whole evolution run (§5.3's loop): evaluate the population, record the generation, stop
// on the exit criteria, else make the next population with the chosen optimizer. The state
// after every generation is complete: formats/gao.h saves it, and a run resumed from it
// continues exactly as the uninterrupted one would have (same populations, same history).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/evolution/cma_es.h"
#include "lib/evolution/genetic_algorithm.h"
#include "lib/evolution/individual.h"
#include "lib/evolution/parallel_evaluation.h"

namespace sinew {

enum class OptimizerKind { GeneticAlgorithm, CmaEs };

// "ga" / "cmaes" and back (false for other text).
std::string optimizer_name(OptimizerKind kind);
bool parse_optimizer(const std::string& text, OptimizerKind& kind);
// "full" / "diagonal" and back.
std::string covariance_name(CmaCovariance covariance);
bool parse_covariance(const std::string& text, CmaCovariance& covariance);

struct EvolutionSettings {
  OptimizerKind optimizer = OptimizerKind::GeneticAlgorithm;
  int population = 50;  // the GA's population, CMA-ES's λ
  std::uint64_t seed = 1;
  double init_range =
      1;  // genes start uniform in ±init_range (GA: every individual; CMA-ES: the mean)
  double init_sigma = 0.5;  // the GA's initial step sizes; CMA-ES's σ^(0)
  GaSettings ga;
  CmaCovariance cma_covariance = CmaCovariance::Full;
  int cma_eigen_interval = 0;  // see CmaSettings
  // Where the search starts, when given (#gene_count; a taught controller's genes): CMA-ES's
  // mean; the GA's first individual, the others it plus their uniform ±init_range draw.
  // Not saved in a .gao: a resumed run is given it again.
  std::vector<double> initial_genes;
};

// Settings out of range are an Error naming the option.
void check_evolution_settings(const EvolutionSettings& settings);

struct EvolutionState {
  EvolutionSettings settings;
  int gene_count = 0;
  int epoch = 0;                          // generations evaluated so far
  std::vector<Individual> population;     // generation `epoch`, evaluated; empty before the first
  std::vector<GenerationRecord> history;  // generations 1…epoch (or none, for a thesis .gao)
  std::optional<Individual> best;  // the fittest of every generation so far (ties: the earliest)
  // CMA-ES: every sample's fitness, [generation − 1][slot]; with the seed and the settings they
  // give the strategy's whole state again (it is replayed on resuming).
  std::vector<std::vector<double>> cma_fitness;
};

struct ExitCriteria {
  int generations = 32;                  // generations to evaluate in this run, ≥ 1
  std::optional<double> target_fitness;  // stop once the best reaches it
  int stagnation = 0;  // stop after this many generations without improvement; 0: never
  double stagnation_tolerance = 0;  // an improvement must exceed this to count
};

enum class ExitReason { Generations, TargetFitness, Stagnation };
std::string exit_reason_text(ExitReason reason);

// What a generation cost, for progress reports.
struct GenerationReport {
  int evaluations = 0;
  double seconds = 0;  // wall time of its evaluations
};

using GenerationCallback = std::function<void(const EvolutionState&, const GenerationReport&)>;
using PopulationEvaluator = std::function<int(std::vector<Individual>& population)>;

class Evolution {
 public:
  // A fresh run: nothing evaluated yet.
  Evolution(const EvolutionSettings& settings, int gene_count);
  // Resumes from a saved state. An inconsistent state (population size, gene counts,
  // unevaluated individuals, a CMA-ES record that does not give back the saved population)
  // is an Error.
  explicit Evolution(EvolutionState state);

  const EvolutionState& state() const { return state_; }

  // Runs until an exit criterion holds; calls `after_generation` after each generation is
  // evaluated and recorded.
  ExitReason run(const ExitCriteria& exit, const Evaluator& evaluate, int threads,
                 const GenerationCallback& after_generation = {});
  // The same with the population's evaluation given whole: `evaluate_all` evaluates every
  // individual not yet evaluated and returns how many (evaluate_population on threads, or
  // spread over processes: train-controller under mpirun).
  ExitReason run(const ExitCriteria& exit, const PopulationEvaluator& evaluate_all,
                 const GenerationCallback& after_generation);

 private:
  std::vector<Individual> next_population();
  CmaEs make_cma() const;
  void record();
  std::optional<ExitReason> should_stop(const ExitCriteria& exit, int generations_run) const;

  EvolutionState state_;
  std::optional<CmaEs> cma_;
};

}  // namespace sinew
