#pragma once
// CMA-ES, the (μ/μ_w, λ) covariance matrix adaptation evolution strategy, as in Hansen's
// tutorial ("The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, 2016; equation
// numbers below are the tutorial's, "T."), with its default parameters (its table 1,
// positive recombination weights only). The strongest general optimizer for small neural
// controllers, here to measure the thesis's GA against.
//
// Two covariance models:
//   full      C is n×n; its eigendecomposition C = B D² Bᵀ is refreshed lazily, every
//             ⌈1/(10 n (c_1 + c_μ))⌉ generations (the tutorial's appendix B.2), or as set
//   diagonal  sep-CMA-ES (Ros & Hansen 2008): C diagonal, learning rates c_1, c_μ times
//             (n + 2)/3; O(n) per sample, for networks of a thousand weights
// Fitness is maximised (CMA-ES minimises −fitness).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "lib/evolution/individual.h"

namespace sinew {

enum class CmaCovariance { Full, Diagonal };

struct CmaSettings {
  int lambda = 50;      // population size λ ≥ 2 (the tutorial's default is 4 + ⌊3 ln n⌋)
  double sigma0 = 0.1;  // initial step size σ^(0) > 0
  CmaCovariance covariance = CmaCovariance::Full;
  int eigen_interval = 0;  // generations between eigendecompositions (full); 0: the tutorial's
};

class CmaEs {
 public:
  // Starts at `mean` (m^(0), #n ≥ 1). Settings out of range are an Error.
  CmaEs(const std::vector<double>& mean, const CmaSettings& settings, std::uint64_t seed);

  // The λ samples of generation `generation` (1-based, counting the updates so far + 1):
  // x_k = m + σ·B·D·z_k (T. eq. 38–40), z_k ~ N(0, I) from the stream of (seed, generation,
  // k). Their step sizes ("variance vectors") are the per-coordinate standard deviations
  // σ·√C_ii.
  std::vector<Individual> sample(int generation) const;

  // The tutorial's selection, recombination and adaptation (T. eq. 41–47) from the evaluated
  // samples of the current generation, in slot order as sample() gave them.
  void update(const std::vector<Individual>& evaluated);

  int updates() const { return updates_; }
  double sigma() const { return sigma_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  int mu() const { return static_cast<int>(weights_.size()); }
  // The diagonal of C.
  Eigen::VectorXd covariance_diagonal() const;

 private:
  void decompose();

  CmaSettings settings_;
  std::uint64_t seed_;
  Eigen::VectorXd mean_;
  double sigma_;
  Eigen::VectorXd weights_;  // w_1 ≥ … ≥ w_μ > 0, Σ = 1
  double mu_eff_, c_sigma_, d_sigma_, c_c_, c_1_, c_mu_, chi_n_;
  int eigen_interval_ = 1;
  Eigen::VectorXd p_sigma_, p_c_;
  Eigen::MatrixXd C_, B_;   // full: C and its eigenvectors
  Eigen::VectorXd diag_C_;  // diagonal: C's diagonal
  Eigen::VectorXd D_;       // √eigenvalues (full) or √diag C
  int updates_ = 0;
  int last_decomposition_ = 0;
};

}  // namespace sinew
