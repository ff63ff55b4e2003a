#include "lib/evolution/parallel_evaluation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <string>
#include <thread>

#include "lib/core/error.h"

namespace sinew {

int thread_count(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int evaluate_population(std::vector<Individual>& population, const Evaluator& evaluate,
                        int threads) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < population.size(); ++i) {
    if (!population[i].evaluated) todo.push_back(i);
  }
  std::vector<std::exception_ptr> errors(todo.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&](int worker) {
    for (std::size_t k; (k = next++) < todo.size();) {
      Individual& individual = population[todo[k]];
      try {
        individual.evaluation = evaluate(individual.genes, worker);
        if (!std::isfinite(individual.evaluation.fitness)) {
          throw Error("chromosome " + std::to_string(todo[k]) +
                      " was given a fitness that is not a finite number");
        }
        individual.evaluated = true;
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  const int workers = std::max(1, std::min(threads, static_cast<int>(todo.size())));
  if (workers == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(work, w);
    for (std::thread& thread : pool) thread.join();
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  return static_cast<int>(todo.size());
}

}  // namespace sinew
