#include "lib/control/bounded_linear_least_squares.h"

#include <algorithm>

namespace sinew {

Eigen::VectorXd bounded_linear_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                             const Eigen::VectorXd& lower,
                                             const Eigen::VectorXd& upper,
                                             const Eigen::VectorXd& start) {
  Eigen::VectorXd x = start;
  BoundedLinearLeastSquares().solve(A, b, lower, upper, x);
  return x;
}

void BoundedLinearLeastSquares::solve_free(const Eigen::MatrixXd& A) {
  const auto count = static_cast<Eigen::Index>(free_.size());
  if (by_count_.size() < free_.size()) by_count_.resize(free_.size());
  FreeColumns& columns = by_count_[free_.size() - 1];
  columns.A_free.resize(A.rows(), count);
  for (Eigen::Index k = 0; k < count; ++k) columns.A_free.col(k) = A.col(free_[k]);
  columns.qr.compute(columns.A_free);
  // HouseholderQR::solve's own steps (Eigen 3.4's _solve_impl), into kept vectors.
  const Eigen::Index rank = std::min(A.rows(), count);
  c_ = rhs_;
  c_.applyOnTheLeft(columns.qr.householderQ().setLength(rank).adjoint());
  columns.qr.matrixQR()
      .topLeftCorner(rank, rank)
      .triangularView<Eigen::Upper>()
      .solveInPlace(c_.topRows(rank));
  y_ = c_.topRows(rank);
}

void BoundedLinearLeastSquares::solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                      Eigen::VectorXd& x) {
  const Eigen::Index n = A.cols();
  x = x.cwiseMax(lower).cwiseMin(upper);
  // Per variable: held at its bound (the lower or upper, whichever it sits on), or free.
  held_.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) held_[i] = x[i] == lower[i] || x[i] == upper[i];
  // A pull is a gradient component this small relative to the problem's scale, or smaller: none.
  const double tolerance = 1e-13 * (A.norm() * (A.norm() + b.norm()) + 1e-300);

  for (int step = 0; step < 4 * n + 20; ++step) {
    free_.clear();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!held_[i]) free_.push_back(i);
    }
    // The least-squares point with the held variables where they are.
    target_ = x;
    if (!free_.empty()) {
      rhs_ = b;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (held_[i]) rhs_ -= A.col(i) * x[i];
      }
      solve_free(A);
      for (std::size_t k = 0; k < free_.size(); ++k) target_[free_[k]] = y_[k];
    }
    // Step towards it, as far as the first bound it crosses, which then holds that variable.
    double fraction = 1;
    Eigen::Index blocking = -1;
    for (const Eigen::Index i : free_) {
      const double to = target_[i] < lower[i]   ? lower[i]
                        : target_[i] > upper[i] ? upper[i]
                                                : target_[i];
      if (to == target_[i]) continue;
      const double f = (to - x[i]) / (target_[i] - x[i]);
      if (f < fraction) {
        fraction = f;
        blocking = i;
      }
    }
    if (blocking >= 0) {
      for (const Eigen::Index i : free_) x[i] += fraction * (target_[i] - x[i]);
      x[blocking] = target_[blocking] < lower[blocking] ? lower[blocking] : upper[blocking];
      held_[blocking] = true;
      continue;
    }
    x = target_;
    // Free the held variable the gradient pulls inward the most; none: the minimum.
    residual_.noalias() = A * x;
    residual_ -= b;
    gradient_.noalias() = A.transpose() * residual_;
    double largest = tolerance;
    Eigen::Index freed = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!held_[i] || lower[i] == upper[i]) continue;
      const double inward = x[i] == lower[i] ? -gradient_[i] : gradient_[i];
      if (inward > largest) {
        largest = inward;
        freed = i;
      }
    }
    if (freed < 0) break;
    held_[freed] = false;
  }
}

}  // namespace sinew
