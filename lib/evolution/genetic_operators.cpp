#include "lib/evolution/genetic_operators.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"

namespace sinew {

double gene_learning_rate(int n) {
  return 1.0 / std::sqrt(2.0 * std::sqrt(static_cast<double>(n)));
}

double chromosome_learning_rate(int n) { return 1.0 / std::sqrt(2.0 * n); }

std::vector<double> scale_fitness(const std::vector<double>& fitness) {
  if (fitness.empty()) return {};
  const auto [worst, best] = std::minmax_element(fitness.begin(), fitness.end());
  const double range = *best - *worst;
  std::vector<double> scaled(fitness.size(), 1.0);
  if (!(range > 0)) return scaled;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    scaled[i] = (fitness[i] - *worst) / range + 1.0 / static_cast<double>(fitness.size());
  }
  return scaled;
}

std::size_t roulette_pick(const std::vector<double>& scaled, double u) {
  double total = 0;
  for (double s : scaled) total += s;
  if (!(total > 0)) throw Error("roulette wheel selection needs a positive total fitness");
  const double R = u * 100;  // eq. 5.5
  double l = 0;
  for (std::size_t i = 0; i < scaled.size(); ++i) {
    const double h = l + scaled[i] / total * 100;  // eq. 5.6, 5.7
    if (l <= R && R < h) return i;
    l = h;
  }
  // R fell past the last section's h by rounding: the last individual with a section.
  for (std::size_t i = scaled.size(); i-- > 0;) {
    if (scaled[i] > 0) return i;
  }
  return scaled.size() - 1;
}

void single_point_crossover(std::vector<double>& child, const std::vector<double>& second,
                            std::size_t cut) {
  std::copy(second.begin() + static_cast<std::ptrdiff_t>(cut), second.end(),
            child.begin() + static_cast<std::ptrdiff_t>(cut));
}

void gaussian_mutation(std::vector<double>& genes, std::vector<double>& sigma, double probability,
                       double sigma_floor, Random& random) {
  const int n = static_cast<int>(genes.size());
  const double tau = gene_learning_rate(n);
  const double tau_prime = chromosome_learning_rate(n);
  const double global = tau_prime * random.normal();  // τ'·N, once per chromosome
  for (int i = 0; i < n; ++i) {
    if (random.uniform() >= probability) continue;
    sigma[i] = std::max(sigma_floor,
                        std::abs(sigma[i]) * std::exp(global + tau * random.normal()));  // eq. 5.8
    genes[i] += sigma[i] * random.normal();                                              // eq. 5.9
  }
}

}  // namespace sinew
