#include "lib/control/bounded_linear_least_squares.h"

#include <vector>

#include <Eigen/QR>

namespace sinew {

Eigen::VectorXd bounded_linear_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                             const Eigen::VectorXd& lower,
                                             const Eigen::VectorXd& upper,
                                             const Eigen::VectorXd& start) {
  const Eigen::Index n = A.cols();
  Eigen::VectorXd x = start.cwiseMax(lower).cwiseMin(upper);
  // Per variable: held at its bound (the lower or upper, whichever it sits on), or free.
  std::vector<bool> held(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) held[i] = x[i] == lower[i] || x[i] == upper[i];
  // A pull is a gradient component this small relative to the problem's scale, or smaller: none.
  const double tolerance = 1e-13 * (A.norm() * (A.norm() + b.norm()) + 1e-300);

  for (int step = 0; step < 4 * n + 20; ++step) {
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!held[i]) free.push_back(i);
    }
    // The least-squares point with the held variables where they are.
    Eigen::VectorXd target = x;
    if (!free.empty()) {
      Eigen::MatrixXd A_free(A.rows(), static_cast<Eigen::Index>(free.size()));
      Eigen::VectorXd rhs = b;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (held[i]) rhs -= A.col(i) * x[i];
      }
      for (std::size_t k = 0; k < free.size(); ++k) A_free.col(k) = A.col(free[k]);
      const Eigen::VectorXd y = A_free.householderQr().solve(rhs);
      for (std::size_t k = 0; k < free.size(); ++k) target[free[k]] = y[k];
    }
    // Step towards it, as far as the first bound it crosses, which then holds that variable.
    double fraction = 1;
    Eigen::Index blocking = -1;
    for (const Eigen::Index i : free) {
      const double to = target[i] < lower[i]   ? lower[i]
                        : target[i] > upper[i] ? upper[i]
                                               : target[i];
      if (to == target[i]) continue;
      const double f = (to - x[i]) / (target[i] - x[i]);
      if (f < fraction) {
        fraction = f;
        blocking = i;
      }
    }
    if (blocking >= 0) {
      for (const Eigen::Index i : free) x[i] += fraction * (target[i] - x[i]);
      x[blocking] = target[blocking] < lower[blocking] ? lower[blocking] : upper[blocking];
      held[blocking] = true;
      continue;
    }
    x = target;
    // Free the held variable the gradient pulls inward the most; none: the minimum.
    const Eigen::VectorXd gradient = A.transpose() * (A * x - b);
    double largest = tolerance;
    Eigen::Index freed = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!held[i] || lower[i] == upper[i]) continue;
      const double inward = x[i] == lower[i] ? -gradient[i] : gradient[i];
      if (inward > largest) {
        largest = inward;
        freed = i;
      }
    }
    if (freed < 0) break;
    held[freed] = false;
  }
  return x;
}

}  // namespace sinew
