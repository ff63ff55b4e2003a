#pragma once
// The thesis's real-valued GA / evolution strategy (§5.3–5.4): elitism, then for every other
// place a parent by roulette wheel on scaled fitness, single-point crossover with a second
// parent with a probability, and self-adaptive Gaussian mutation. The thesis's successful
// run used mutation with elitism and no crossover (appendix C: CROSSOVER PROB=0).

#include <cstdint>
#include <vector>

#include "lib/evolution/individual.h"

namespace sinew {

struct GaSettings {
  double elite_fraction = 0.1;      // of the population, passed on unchanged (and not re-evaluated)
  double mutation_probability = 1;  // per gene (appendix C's run: 0.0175)
  double crossover_probability = 0;  // per child (appendix C's run: 0)
  double sigma_floor = 1e-6;         // the least step size mutation leaves
};

// A fraction outside [0, 1], a probability outside [0, 1] or a negative floor is an Error
// naming the option.
void check_ga_settings(const GaSettings& settings);

// How many elites a population of `size` keeps: round(fraction·size), at least 1 when the
// fraction is positive, at most the whole population.
int elite_count(double fraction, int size);

// Generation 1: `size` individuals of `gene_count` genes, each gene uniform in
// [−init_range, init_range], every step size `init_sigma`.
std::vector<Individual> initial_population(int size, int gene_count, double init_range,
                                           double init_sigma, std::uint64_t seed);

// Generation `generation` (≥ 2) from the evaluated previous one: the elites first (fittest
// first, ties by place, still evaluated), then for each remaining slot a child of roulette-
// chosen parents, from its own random streams (random_streams.h).
std::vector<Individual> next_ga_population(const std::vector<Individual>& evaluated,
                                           const GaSettings& settings, std::uint64_t seed,
                                           int generation);

}  // namespace sinew
