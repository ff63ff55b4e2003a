#pragma once
// A member of an evolving population (§5.4.1): a real-valued chromosome (the network's
// weights), its self-adaptive step sizes (the "variance vector" of eq. 5.8 and appendix C's
// .gao; standard deviations, in the genes' units), and, once evaluated, its fitness. Fitness
// is maximised; sinew's objectives give −error, so 0 is perfect (lib/objectives).

#include <string>
#include <vector>

namespace sinew {

// What evaluating one chromosome gives: its fitness, and the terms it is made of (named by
// the evaluator, logged separately; empty for plain functions).
struct Evaluation {
  double fitness = 0;
  std::vector<double> terms;
  // Where the evaluation failed on part of its work (a training clip whose simulation blew
  // up): the first such part (-1: none) and the failure's message. Not saved in a .gao.
  int failed_part = -1;
  std::string failure;
};

struct Individual {
  std::vector<double> genes;
  std::vector<double> sigma;  // one per gene
  bool evaluated = false;
  Evaluation evaluation;  // valid when evaluated
  // Where it was made: the generation (1 = the initial population) and its slot there.
  int generation = 0;
  int slot = 0;

  double fitness() const { return evaluation.fitness; }
};

// One generation's summary, as the fitness log and the .gao's history keep it.
struct GenerationRecord {
  int generation = 0;  // 1-based
  double best = 0, mean = 0, worst = 0;
  std::vector<double> best_terms;  // the best individual's terms
};

// The summary of an evaluated population (`generation` 1-based).
GenerationRecord summarize(int generation, const std::vector<Individual>& population);

// The index of the fittest individual; ties go to the lower index.
std::size_t fittest(const std::vector<Individual>& population);

}  // namespace sinew
