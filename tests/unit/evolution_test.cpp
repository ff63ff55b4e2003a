#include "lib/evolution/evolution.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "error_text.h"

using namespace sinew;

namespace {

// Benchmark functions as fitness (maximised): minus the usual function to minimise.
Evaluation sphere(const std::vector<double>& x, int) {
  double sum = 0;
  for (double v : x) sum += v * v;
  return {-sum, {sum}};
}

Evaluation rosenbrock(const std::vector<double>& x, int) {
  double sum = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    sum += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  }
  return {-sum, {}};
}

Evaluation rastrigin(const std::vector<double>& x, int) {
  const double pi = std::acos(-1.0);
  double sum = 10.0 * static_cast<double>(x.size());
  for (double v : x) sum += v * v - 10 * std::cos(2 * pi * v);
  return {-sum, {}};
}

EvolutionSettings cma_settings(int population, double init_range, double sigma,
                               CmaCovariance covariance) {
  EvolutionSettings settings;
  settings.optimizer = OptimizerKind::CmaEs;
  settings.population = population;
  settings.init_range = init_range;
  settings.init_sigma = sigma;
  settings.cma_covariance = covariance;
  return settings;
}

double run_best(const EvolutionSettings& settings, int genes, const Evaluator& f, int generations,
                int threads = 1) {
  Evolution evolution(settings, genes);
  ExitCriteria exit;
  exit.generations = generations;
  evolution.run(exit, f, threads);
  return evolution.state().best->fitness();
}

}  // namespace

TEST_CASE("CMA-ES converges on the sphere, Rosenbrock and Rastrigin", "[evolution]") {
  for (CmaCovariance covariance : {CmaCovariance::Full, CmaCovariance::Diagonal}) {
    CAPTURE(covariance_name(covariance));
    CHECK(run_best(cma_settings(10, 3, 1, covariance), 10, sphere, 200) > -1e-10);
    // Rastrigin in 2-D with a large population (20 seeds of 20 find the global minimum)
    CHECK(run_best(cma_settings(200, 4, 3, covariance), 2, rastrigin, 100) > -1e-8);
  }
  // Rosenbrock's curved valley needs the full covariance
  CHECK(run_best(cma_settings(10, 0.5, 0.5, CmaCovariance::Full), 5, rosenbrock, 800) > -1e-8);
}

TEST_CASE("the thesis's GA improves on the sphere, Rosenbrock and Rastrigin", "[evolution]") {
  EvolutionSettings settings;
  settings.population = 30;
  settings.init_range = 3;
  settings.init_sigma = 0.5;
  for (const Evaluator& f : {Evaluator(sphere), Evaluator(rosenbrock), Evaluator(rastrigin)}) {
    const double start = run_best(settings, 5, f, 1);
    const double end = run_best(settings, 5, f, 150);
    CHECK(end > start);
    CHECK(end > 0.05 * start);  // twentyfold better at least
  }
  CHECK(run_best(settings, 5, sphere, 150) > -1e-3);
}

TEST_CASE("every generation keeps its elites: the best never gets worse", "[evolution]") {
  EvolutionSettings settings;
  settings.population = 20;
  settings.ga.crossover_probability = 0.5;
  Evolution evolution(settings, 8);
  ExitCriteria exit;
  exit.generations = 30;
  double best = -1e300;
  evolution.run(exit, Evaluator(rastrigin), 1,
                [&](const EvolutionState& state, const GenerationReport& report) {
                  CHECK(state.history.back().best >= best);
                  best = state.history.back().best;
                  CHECK(report.evaluations ==
                        (state.epoch == 1 ? 20 : 18));  // 10% elites are not evaluated again
                });
}

namespace {

void check_same(const EvolutionState& a, const EvolutionState& b) {
  REQUIRE(a.epoch == b.epoch);
  REQUIRE(a.population.size() == b.population.size());
  for (std::size_t i = 0; i < a.population.size(); ++i) {
    CHECK(a.population[i].genes == b.population[i].genes);
    CHECK(a.population[i].sigma == b.population[i].sigma);
    CHECK(a.population[i].fitness() == b.population[i].fitness());
  }
  REQUIRE(a.history.size() == b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) CHECK(a.history[g].mean == b.history[g].mean);
  CHECK(a.best->genes == b.best->genes);
}

}  // namespace

TEST_CASE("10 generations in one run or 5 and 5 resumed give the same state", "[evolution]") {
  EvolutionSettings ga;
  ga.population = 12;
  ga.ga.crossover_probability = 0.3;
  ga.ga.mutation_probability = 0.5;
  for (const EvolutionSettings& settings : {ga, cma_settings(12, 1, 0.3, CmaCovariance::Full),
                                            cma_settings(12, 1, 0.3, CmaCovariance::Diagonal)}) {
    CAPTURE(optimizer_name(settings.optimizer));
    ExitCriteria ten, five;
    ten.generations = 10;
    five.generations = 5;
    Evolution whole(settings, 6);
    whole.run(ten, Evaluator(rosenbrock), 1);
    Evolution first(settings, 6);
    first.run(five, Evaluator(rosenbrock), 1);
    Evolution second(first.state());
    second.run(five, Evaluator(rosenbrock), 1);
    check_same(whole.state(), second.state());
  }
}

TEST_CASE("any thread count gives the same run", "[evolution]") {
  for (const EvolutionSettings& settings :
       {EvolutionSettings(), cma_settings(16, 1, 0.3, CmaCovariance::Full)}) {
    ExitCriteria exit;
    exit.generations = 6;
    Evolution one(settings, 7), four(settings, 7);
    one.run(exit, Evaluator(rastrigin), 1);
    four.run(exit, Evaluator(rastrigin), 4);
    check_same(one.state(), four.state());
  }
}

TEST_CASE("the run stops at a target fitness or on stagnation", "[evolution]") {
  EvolutionSettings settings = cma_settings(10, 3, 1, CmaCovariance::Full);
  ExitCriteria exit;
  exit.generations = 1000;
  exit.target_fitness = -1e-3;
  Evolution evolution(settings, 4);
  CHECK(evolution.run(exit, Evaluator(sphere), 1) == ExitReason::TargetFitness);
  CHECK(evolution.state().best->fitness() >= -1e-3);
  CHECK(evolution.state().epoch < 1000);

  // a flat function never improves
  ExitCriteria flat;
  flat.generations = 1000;
  flat.stagnation = 4;
  Evolution stuck(EvolutionSettings(), 3);
  CHECK(stuck.run(
            flat,
            [](const std::vector<double>&, int) {
              return Evaluation{-1, {}};
            },
            1) == ExitReason::Stagnation);
  CHECK(stuck.state().epoch == 5);
}

TEST_CASE("a state that does not fit is refused on resuming", "[evolution]") {
  EvolutionSettings settings = cma_settings(6, 1, 0.3, CmaCovariance::Diagonal);
  Evolution run(settings, 3);
  ExitCriteria exit;
  exit.generations = 3;
  run.run(exit, Evaluator(sphere), 1);
  EvolutionState edited = run.state();
  edited.population[2].genes[1] += 1e-9;
  CHECK(test::error_text([&] { Evolution{edited}; }) ==
        "the saved population is not what CMA-ES gives with the saved seed and history (another "
        "build, or an "
        "edited file): chromosome 2 differs");
  EvolutionState short_population = run.state();
  short_population.population.pop_back();
  CHECK(test::error_text([&] { Evolution{short_population}; }) ==
        "a saved population to resume from needs 6 evaluated individuals");
  CHECK(test::error_text([] { Evolution(EvolutionSettings(), 0); }) ==
        "a chromosome needs at least one gene");
}
