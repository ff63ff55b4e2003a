#include "lib/evolution/genetic_algorithm.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lib/core/error.h"
#include "lib/evolution/genetic_operators.h"
#include "lib/evolution/random_streams.h"

namespace sinew {

void check_ga_settings(const GaSettings& settings) {
  const auto unit = [](double value, const char* what) {
    if (!(value >= 0 && value <= 1))
      throw Error(std::string(what) + " must lie in [0, 1], not " + std::to_string(value));
  };
  unit(settings.elite_fraction, "the elite fraction");
  unit(settings.mutation_probability, "the mutation probability");
  unit(settings.crossover_probability, "the crossover probability");
  if (!(settings.sigma_floor >= 0)) throw Error("the step size floor must not be negative");
}

int elite_count(double fraction, int size) {
  if (fraction <= 0) return 0;
  return std::clamp(static_cast<int>(std::lround(fraction * size)), 1, size);
}

std::vector<Individual> initial_population(int size, int gene_count, double init_range,
                                           double init_sigma, std::uint64_t seed) {
  std::vector<Individual> population(size);
  for (int slot = 0; slot < size; ++slot) {
    Random random = random_stream(seed, 1, slot, StreamPurpose::Initial);
    Individual& individual = population[slot];
    individual.generation = 1;
    individual.slot = slot;
    individual.genes.resize(gene_count);
    for (double& gene : individual.genes) gene = init_range * (2 * random.uniform() - 1);
    individual.sigma.assign(gene_count, init_sigma);
  }
  return population;
}

std::vector<Individual> next_ga_population(const std::vector<Individual>& evaluated,
                                           const GaSettings& settings, std::uint64_t seed,
                                           int generation) {
  const int size = static_cast<int>(evaluated.size());
  std::vector<int> order(size);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return evaluated[a].fitness() > evaluated[b].fitness(); });
  std::vector<double> fitness;
  for (const Individual& individual : evaluated) fitness.push_back(individual.fitness());
  const std::vector<double> scaled = scale_fitness(fitness);

  std::vector<Individual> next;
  const int elites = elite_count(settings.elite_fraction, size);
  for (int e = 0; e < elites; ++e) next.push_back(evaluated[order[e]]);
  for (int slot = elites; slot < size; ++slot) {
    Random selection = random_stream(seed, generation, slot, StreamPurpose::Selection);
    Random crossover = random_stream(seed, generation, slot, StreamPurpose::Crossover);
    Random mutation = random_stream(seed, generation, slot, StreamPurpose::Mutation);
    const Individual& first = evaluated[roulette_pick(scaled, selection.uniform())];
    Individual child;
    child.genes = first.genes;
    child.sigma = first.sigma;
    child.generation = generation;
    child.slot = slot;
    if (child.genes.size() > 1 && crossover.uniform() < settings.crossover_probability) {
      const Individual& second = evaluated[roulette_pick(scaled, selection.uniform())];
      const std::size_t cut =
          1 + static_cast<std::size_t>(crossover.uniform() * (child.genes.size() - 1));
      single_point_crossover(child.genes, second.genes, cut);
      single_point_crossover(child.sigma, second.sigma, cut);
    }
    gaussian_mutation(child.genes, child.sigma, settings.mutation_probability, settings.sigma_floor,
                      mutation);
    next.push_back(std::move(child));
  }
  return next;
}

}  // namespace sinew
