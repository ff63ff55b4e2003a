#include "lib/evolution/cma_es.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "lib/core/error.h"
#include "lib/evolution/random_streams.h"

namespace sinew {

CmaEs::CmaEs(const std::vector<double>& mean, const CmaSettings& settings, std::uint64_t seed)
    : settings_(settings), seed_(seed), sigma_(settings.sigma0) {
  if (mean.empty()) throw Error("CMA-ES needs at least one dimension");
  if (settings.lambda < 2)
    throw Error("CMA-ES needs a population of at least 2, not " + std::to_string(settings.lambda));
  if (!(settings.sigma0 > 0)) throw Error("the initial CMA-ES step size must be positive");
  if (settings.eigen_interval < 0)
    throw Error("the eigendecomposition interval must not be negative");
  const double n = static_cast<double>(mean.size());
  mean_ = Eigen::Map<const Eigen::VectorXd>(mean.data(), static_cast<Eigen::Index>(mean.size()));

  // Table 1 of the tutorial: selection and recombination (T. eq. 49, positive weights).
  const int lambda = settings.lambda;
  const int mu = lambda / 2;
  weights_.resize(mu);
  for (int i = 0; i < mu; ++i) weights_[i] = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mu_eff_ = 1.0 / weights_.squaredNorm();
  // step-size control (T. eq. 55)
  c_sigma_ = (mu_eff_ + 2) / (n + mu_eff_ + 5);
  d_sigma_ = 1 + 2 * std::max(0.0, std::sqrt((mu_eff_ - 1) / (n + 1)) - 1) + c_sigma_;
  // covariance matrix adaptation (T. eq. 56–58)
  c_c_ = (4 + mu_eff_ / n) / (n + 4 + 2 * mu_eff_ / n);
  c_1_ = 2 / ((n + 1.3) * (n + 1.3) + mu_eff_);
  c_mu_ = std::min(1 - c_1_, 2 * (mu_eff_ - 2 + 1 / mu_eff_) / ((n + 2) * (n + 2) + mu_eff_));
  if (settings.covariance == CmaCovariance::Diagonal) {
    // sep-CMA-ES: a diagonal C learns (n + 2)/3 times faster
    const double speed = (n + 2) / 3;
    c_1_ = std::min(1.0, c_1_ * speed);
    c_mu_ = std::min(1 - c_1_, c_mu_ * speed);
  }
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));  // E‖N(0, I)‖
  eigen_interval_ = settings.eigen_interval > 0
                        ? settings.eigen_interval
                        : std::max(1, static_cast<int>(std::ceil(1 / (10 * n * (c_1_ + c_mu_)))));

  const Eigen::Index size = mean_.size();
  p_sigma_ = Eigen::VectorXd::Zero(size);
  p_c_ = Eigen::VectorXd::Zero(size);
  D_ = Eigen::VectorXd::Ones(size);
  if (settings.covariance == CmaCovariance::Full) {
    C_ = Eigen::MatrixXd::Identity(size, size);
    B_ = Eigen::MatrixXd::Identity(size, size);
  } else {
    diag_C_ = Eigen::VectorXd::Ones(size);
  }
}

Eigen::VectorXd CmaEs::covariance_diagonal() const {
  return settings_.covariance == CmaCovariance::Full ? Eigen::VectorXd(C_.diagonal()) : diag_C_;
}

std::vector<Individual> CmaEs::sample(int generation) const {
  const Eigen::Index n = mean_.size();
  const Eigen::VectorXd coordinate_sigma = sigma_ * covariance_diagonal().cwiseSqrt();
  std::vector<Individual> samples(settings_.lambda);
  Eigen::VectorXd z(n), y(n);
  for (int k = 0; k < settings_.lambda; ++k) {
    Random random = random_stream(seed_, generation, k, StreamPurpose::Sample);
    for (Eigen::Index i = 0; i < n; ++i) z[i] = random.normal();  // T. eq. 38
    if (settings_.covariance == CmaCovariance::Full) {
      y.noalias() = B_ * D_.cwiseProduct(z);  // T. eq. 39: y ~ N(0, C)
    } else {
      y = D_.cwiseProduct(z);
    }
    Individual& individual = samples[k];
    individual.generation = generation;
    individual.slot = k;
    const Eigen::VectorXd x = mean_ + sigma_ * y;  // T. eq. 40
    individual.genes.assign(x.data(), x.data() + n);
    individual.sigma.assign(coordinate_sigma.data(), coordinate_sigma.data() + n);
  }
  return samples;
}

void CmaEs::update(const std::vector<Individual>& evaluated) {
  if (static_cast<int>(evaluated.size()) != settings_.lambda) {
    throw Error("CMA-ES was given " + std::to_string(evaluated.size()) +
                " samples, not λ = " + std::to_string(settings_.lambda));
  }
  const Eigen::Index n = mean_.size();
  const int mu = this->mu();
  // Selection: the μ fittest (T. eq. 41), ties by slot.
  std::vector<int> order(evaluated.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return evaluated[a].fitness() > evaluated[b].fitness(); });
  Eigen::MatrixXd Y(n, mu);  // y_i:λ = (x_i:λ − m) / σ
  for (int i = 0; i < mu; ++i) {
    const std::vector<double>& x = evaluated[order[i]].genes;
    Y.col(i) = (Eigen::Map<const Eigen::VectorXd>(x.data(), n) - mean_) / sigma_;
  }
  const Eigen::VectorXd y_w = Y * weights_;  // T. eq. 41
  mean_ += sigma_ * y_w;                     // T. eq. 42 (c_m = 1)

  // Step-size control (T. eq. 43–44): C^(−1/2) y_w = B D⁻¹ Bᵀ y_w.
  Eigen::VectorXd whitened;
  if (settings_.covariance == CmaCovariance::Full) {
    whitened = B_ * (B_.transpose() * y_w).cwiseQuotient(D_);
  } else {
    whitened = y_w.cwiseQuotient(D_);
  }
  p_sigma_ = (1 - c_sigma_) * p_sigma_ + std::sqrt(c_sigma_ * (2 - c_sigma_) * mu_eff_) * whitened;
  sigma_ *= std::exp((c_sigma_ / d_sigma_) * (p_sigma_.norm() / chi_n_ - 1));

  // Covariance matrix adaptation (T. eq. 45–47), with the stall h_σ of the tutorial's
  // appendix: no rank-one update while ‖p_σ‖ is large.
  const double generations = updates_ + 1;
  const double h_sigma = p_sigma_.norm() / std::sqrt(1 - std::pow(1 - c_sigma_, 2 * generations)) <
                                 (1.4 + 2 / (static_cast<double>(n) + 1)) * chi_n_
                             ? 1.0
                             : 0.0;
  p_c_ = (1 - c_c_) * p_c_ + h_sigma * std::sqrt(c_c_ * (2 - c_c_) * mu_eff_) * y_w;
  const double delta = (1 - h_sigma) * c_c_ * (2 - c_c_);
  const double keep = 1 + c_1_ * delta - c_1_ - c_mu_;  // Σ w_i = 1
  if (settings_.covariance == CmaCovariance::Full) {
    C_ *= keep;
    C_.noalias() += c_1_ * p_c_ * p_c_.transpose();
    C_.noalias() += c_mu_ * Y * weights_.asDiagonal() * Y.transpose();
  } else {
    diag_C_ = keep * diag_C_ + c_1_ * p_c_.cwiseAbs2() + c_mu_ * Y.cwiseAbs2() * weights_;
  }
  ++updates_;
  decompose();
}

void CmaEs::decompose() {
  if (settings_.covariance == CmaCovariance::Diagonal) {
    D_ = diag_C_.cwiseSqrt();
    return;
  }
  if (updates_ - last_decomposition_ < eigen_interval_) return;
  last_decomposition_ = updates_;
  // Symmetrise against rounding, then C = B D² Bᵀ.
  C_ = (C_ + C_.transpose()).eval() / 2;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(C_);
  B_ = solver.eigenvectors();
  D_ = solver.eigenvalues().cwiseMax(std::numeric_limits<double>::min()).cwiseSqrt();
}

}  // namespace sinew
