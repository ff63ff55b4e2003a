#pragma once
// Evaluating a population on several threads. Each result depends only on the chromosome,
// and lands in its own individual, so any thread count gives the same population.

#include <functional>
#include <vector>

#include "lib/evolution/individual.h"

namespace sinew {

// Evaluates one chromosome on worker `worker` (0 ≤ worker < threads): the evaluator may keep
// per-worker state (a physics world each), never shared between workers.
using Evaluator = std::function<Evaluation(const std::vector<double>& genes, int worker)>;

// Evaluates every individual not yet evaluated, on `threads` ≥ 1 threads (never more than
// there are individuals to evaluate). Returns how many it evaluated. Should evaluations
// throw, the error of the first such individual (by place) is rethrown once all have
// stopped.
int evaluate_population(std::vector<Individual>& population, const Evaluator& evaluate,
                        int threads);

// The number of threads to use for `requested` (0: every core the machine has).
int thread_count(int requested);

}  // namespace sinew
