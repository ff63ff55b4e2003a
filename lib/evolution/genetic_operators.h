#pragma once
// The thesis's genetic operators (§5.4.2), one function each: fitness scaling and roulette
// wheel selection (eq. 5.5–5.7), single-point crossover (fig. 5.2), and self-adaptive
// Gaussian mutation (eq. 5.8–5.11).

#include <vector>

#include "lib/core/random.h"

namespace sinew {

// eq. 5.10: τ = 1 / √(2√n), the per-gene learning rate of the step sizes, for n genes.
double gene_learning_rate(int n);
// eq. 5.11: τ' = 1 / √(2n), the per-chromosome learning rate.
double chromosome_learning_rate(int n);

// Fitness scaling before the roulette wheel (§5.4.2.1: raw fitness may be signed, and a few
// individuals far ahead would take the whole wheel): linear windowing of `fitness` (any
// sign, #population) to s_i = (F_i − F_worst) / (F_best − F_worst) + 1/N, so that the best
// gets about twice the average share and the worst a small one (1/N against 1 + 1/N); all
// equal: every s_i = 1.
std::vector<double> scale_fitness(const std::vector<double>& fitness);

// eq. 5.5–5.7: one spin of the roulette wheel over the (non-negative, not all zero) scaled
// fitness `scaled`. `u` ∈ [0, 1) is the spin: R = 100·u (eq. 5.5); each individual's section
// is P_r(i) = F_i / ΣF · 100 percent (eq. 5.7), from l to h = l + P_r(i) (eq. 5.6); the
// individual whose section holds R, l ≤ R < h, is chosen.
std::size_t roulette_pick(const std::vector<double>& scaled, double u);

// Single-point crossover (fig. 5.2): `child`, a copy of the first parent, takes the second
// parent's values from `cut` on (0 < cut < #values). Applied to the genes and to their step
// sizes alike.
void single_point_crossover(std::vector<double>& child, const std::vector<double>& second,
                            std::size_t cut);

// eq. 5.8–5.9: self-adaptive Gaussian mutation of one chromosome: with N drawn once for the
// chromosome, each gene i is mutated with probability `probability`:
//   σ'_i = σ_i · exp(τ'·N + τ·N_i)  (eq. 5.8; |σ_i|, since a standard deviation's sign does not
//                                    matter and appendix C's sample has negative ones)
//   x'_i = x_i + σ'_i · N'_i        (eq. 5.9: x_i + N(0, σ'_i))
// with τ, τ' of eq. 5.10–5.11 for n = #genes, and σ'_i held at least `sigma_floor` (so that
// a step size never collapses to 0). `genes` and `sigma` have one entry per gene.
void gaussian_mutation(std::vector<double>& genes, std::vector<double>& sigma, double probability,
                       double sigma_floor, Random& random);

}  // namespace sinew
