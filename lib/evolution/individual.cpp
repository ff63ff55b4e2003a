#include "lib/evolution/individual.h"

#include "lib/core/error.h"

namespace sinew {

std::size_t fittest(const std::vector<Individual>& population) {
  if (population.empty()) throw Error("an empty population has no fittest individual");
  std::size_t best = 0;
  for (std::size_t i = 1; i < population.size(); ++i) {
    if (population[i].fitness() > population[best].fitness()) best = i;
  }
  return best;
}

GenerationRecord summarize(int generation, const std::vector<Individual>& population) {
  GenerationRecord record;
  record.generation = generation;
  const std::size_t best = fittest(population);
  record.best = population[best].fitness();
  record.best_terms = population[best].evaluation.terms;
  record.worst = record.best;
  double sum = 0;
  for (const Individual& individual : population) {
    sum += individual.fitness();
    if (individual.fitness() < record.worst) record.worst = individual.fitness();
  }
  record.mean = sum / static_cast<double>(population.size());
  return record;
}

}  // namespace sinew
