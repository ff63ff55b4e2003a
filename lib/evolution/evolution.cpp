#include "lib/evolution/evolution.h"

#include <algorithm>
#include <chrono>

#include "lib/core/enum_names.h"
#include "lib/core/error.h"
#include "lib/evolution/random_streams.h"

namespace sinew {

namespace {

const EnumName<OptimizerKind> kOptimizers[] = {{OptimizerKind::GeneticAlgorithm, "ga"},
                                               {OptimizerKind::CmaEs, "cmaes"}};
const EnumName<CmaCovariance> kCovariances[] = {{CmaCovariance::Full, "full"},
                                                {CmaCovariance::Diagonal, "diagonal"}};

}  // namespace

std::string optimizer_name(OptimizerKind kind) { return enum_name(kOptimizers, kind); }
bool parse_optimizer(const std::string& text, OptimizerKind& kind) {
  return parse_enum_name(kOptimizers, text, kind);
}
std::string covariance_name(CmaCovariance covariance) {
  return enum_name(kCovariances, covariance);
}
bool parse_covariance(const std::string& text, CmaCovariance& covariance) {
  return parse_enum_name(kCovariances, text, covariance);
}

std::string exit_reason_text(ExitReason reason) {
  switch (reason) {
    case ExitReason::Generations:
      return "the generations were run";
    case ExitReason::TargetFitness:
      return "the target fitness was reached";
    case ExitReason::Stagnation:
      break;
  }
  return "the best fitness stagnated";
}

void check_evolution_settings(const EvolutionSettings& settings) {
  if (settings.population < 2)
    throw Error("the population needs at least 2 individuals, not " +
                std::to_string(settings.population));
  if (!(settings.init_range >= 0)) throw Error("the initial gene range must not be negative");
  if (!(settings.init_sigma > 0)) throw Error("the initial step size must be positive");
  if (settings.cma_eigen_interval < 0)
    throw Error("the eigendecomposition interval must not be negative");
  check_ga_settings(settings.ga);
}

namespace {

// CMA-ES's start: the mean drawn as a GA individual's genes would be.
std::vector<double> cma_start(const EvolutionSettings& settings, int gene_count) {
  if (!settings.initial_genes.empty()) return settings.initial_genes;
  Random random = random_stream(settings.seed, 0, 0, StreamPurpose::Initial);
  std::vector<double> mean(gene_count);
  for (double& gene : mean) gene = settings.init_range * (2 * random.uniform() - 1);
  return mean;
}

}  // namespace

CmaEs Evolution::make_cma() const {
  CmaSettings cma;
  cma.lambda = state_.settings.population;
  cma.sigma0 = state_.settings.init_sigma;
  cma.covariance = state_.settings.cma_covariance;
  cma.eigen_interval = state_.settings.cma_eigen_interval;
  return CmaEs(cma_start(state_.settings, state_.gene_count), cma, state_.settings.seed);
}

Evolution::Evolution(const EvolutionSettings& settings, int gene_count) {
  check_evolution_settings(settings);
  if (gene_count < 1) throw Error("a chromosome needs at least one gene");
  if (!settings.initial_genes.empty() &&
      static_cast<int>(settings.initial_genes.size()) != gene_count) {
    throw Error("the initial genes are " + std::to_string(settings.initial_genes.size()) +
                ", the chromosome " + std::to_string(gene_count));
  }
  state_.settings = settings;
  state_.gene_count = gene_count;
  if (settings.optimizer == OptimizerKind::CmaEs) cma_ = make_cma();
}

Evolution::Evolution(EvolutionState state) : state_(std::move(state)) {
  check_evolution_settings(state_.settings);
  const int size = state_.settings.population;
  if (state_.epoch < 1 || static_cast<int>(state_.population.size()) != size) {
    throw Error("a saved population to resume from needs " + std::to_string(size) +
                " evaluated individuals");
  }
  for (const Individual& individual : state_.population) {
    if (!individual.evaluated || static_cast<int>(individual.genes.size()) != state_.gene_count ||
        individual.sigma.size() != individual.genes.size()) {
      throw Error("every saved individual needs its fitness and " +
                  std::to_string(state_.gene_count) + " genes and step sizes");
    }
  }
  if (!state_.history.empty() && static_cast<int>(state_.history.size()) != state_.epoch) {
    throw Error("the saved history has " + std::to_string(state_.history.size()) +
                " generations, the population is of generation " + std::to_string(state_.epoch));
  }
  if (!state_.best) state_.best = state_.population[fittest(state_.population)];
  if (state_.settings.optimizer != OptimizerKind::CmaEs) return;
  // CMA-ES: replay generations 1…epoch − 1 from the recorded fitness; generation `epoch`'s
  // samples must then be the saved population.
  if (static_cast<int>(state_.cma_fitness.size()) != state_.epoch) {
    throw Error("resuming CMA-ES needs the fitness of every sample of every generation so far");
  }
  cma_ = make_cma();
  for (int generation = 1;; ++generation) {
    std::vector<Individual> samples = cma_->sample(generation);
    if (generation == state_.epoch) {
      for (int k = 0; k < size; ++k) {
        if (samples[k].genes != state_.population[k].genes) {
          throw Error(
              "the saved population is not what CMA-ES gives with the saved seed and history "
              "(another build, or an edited file): chromosome " +
              std::to_string(k) + " differs");
        }
      }
      break;
    }
    const std::vector<double>& fitness = state_.cma_fitness[generation - 1];
    if (static_cast<int>(fitness.size()) != size)
      throw Error("the CMA-ES record of generation " + std::to_string(generation) +
                  " is incomplete");
    for (int k = 0; k < size; ++k) {
      samples[k].evaluated = true;
      samples[k].evaluation.fitness = fitness[k];
    }
    cma_->update(samples);
  }
}

std::vector<Individual> Evolution::next_population() {
  const int generation = state_.epoch + 1;
  if (state_.settings.optimizer == OptimizerKind::CmaEs) {
    if (state_.epoch > 0) cma_->update(state_.population);
    return cma_->sample(generation);
  }
  if (state_.epoch == 0) {
    std::vector<Individual> first = initial_population(
        state_.settings.population, state_.gene_count, state_.settings.init_range,
        state_.settings.init_sigma, state_.settings.seed);
    const std::vector<double>& start = state_.settings.initial_genes;
    for (std::size_t k = 0; k < first.size() && !start.empty(); ++k) {
      for (std::size_t i = 0; i < start.size(); ++i)
        first[k].genes[i] = (k ? first[k].genes[i] : 0) + start[i];
    }
    return first;
  }
  return next_ga_population(state_.population, state_.settings.ga, state_.settings.seed,
                            generation);
}

void Evolution::record() {
  ++state_.epoch;
  state_.history.push_back(summarize(state_.epoch, state_.population));
  const Individual& best = state_.population[fittest(state_.population)];
  if (!state_.best || best.fitness() > state_.best->fitness()) state_.best = best;
  if (state_.settings.optimizer == OptimizerKind::CmaEs) {
    std::vector<double> fitness;
    for (const Individual& individual : state_.population) fitness.push_back(individual.fitness());
    state_.cma_fitness.push_back(std::move(fitness));
  }
}

std::optional<ExitReason> Evolution::should_stop(const ExitCriteria& exit,
                                                 int generations_run) const {
  if (exit.target_fitness && state_.best->fitness() >= *exit.target_fitness)
    return ExitReason::TargetFitness;
  const std::vector<GenerationRecord>& history = state_.history;
  if (exit.stagnation > 0 && static_cast<int>(history.size()) > exit.stagnation) {
    // The best so far now, and `stagnation` generations ago.
    double now = history.front().best, before = now;
    const std::size_t then = history.size() - 1 - static_cast<std::size_t>(exit.stagnation);
    for (std::size_t g = 0; g < history.size(); ++g) {
      now = std::max(now, history[g].best);
      if (g == then) before = now;
    }
    if (now - before <= exit.stagnation_tolerance) return ExitReason::Stagnation;
  }
  if (generations_run >= exit.generations) return ExitReason::Generations;
  return std::nullopt;
}

ExitReason Evolution::run(const ExitCriteria& exit, const Evaluator& evaluate, int threads,
                          const GenerationCallback& after_generation) {
  return run(
      exit,
      [&](std::vector<Individual>& population) {
        return evaluate_population(population, evaluate, threads);
      },
      after_generation);
}

ExitReason Evolution::run(const ExitCriteria& exit, const PopulationEvaluator& evaluate_all,
                          const GenerationCallback& after_generation) {
  if (exit.generations < 1) throw Error("a run needs at least one generation");
  for (int run = 1;; ++run) {
    state_.population = next_population();
    const auto start = std::chrono::steady_clock::now();
    GenerationReport report;
    report.evaluations = evaluate_all(state_.population);
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    record();
    if (after_generation) after_generation(state_, report);
    if (std::optional<ExitReason> reason = should_stop(exit, run)) return *reason;
  }
}

}  // namespace sinew
