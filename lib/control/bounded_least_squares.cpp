#include "lib/control/bounded_least_squares.h"

#include <algorithm>

#include <Eigen/Cholesky>

namespace sinew {

Eigen::VectorXd bounded_least_squares(const Residual& residual, Eigen::VectorXd x,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                      const PartialResidual& partial) {
  const Eigen::Index n = x.size();
  auto clamp = [&](Eigen::VectorXd& v) { v = v.cwiseMax(lower).cwiseMin(upper); };
  Eigen::VectorXd r = residual(x);
  double lambda = 1e-3;
  const double h = 1e-7;  // the finite-difference step of the Jacobian
  for (int iteration = 0; iteration < 100 && r.lpNorm<Eigen::Infinity>() > 1e-12; ++iteration) {
    Eigen::MatrixXd J(r.size(), n);
    Eigen::VectorXd plus = x, minus = x, r_plus = r, r_minus = r;
    for (Eigen::Index i = 0; i < n; ++i) {
      plus[i] += h;
      minus[i] -= h;
      if (partial) {
        partial(plus, i, r_plus);
        partial(minus, i, r_minus);
        J.col(i) = (r_plus - r_minus) / (2 * h);
        r_plus = r;
        r_minus = r;
      } else {
        J.col(i) = (residual(plus) - residual(minus)) / (2 * h);
      }
      plus[i] = x[i];
      minus[i] = x[i];
    }
    Eigen::MatrixXd JtJ = J.transpose() * J;
    Eigen::VectorXd gradient = J.transpose() * r;
    // A coordinate held at a bound by the descent (the gradient pushes it outward) stays
    // there: the others take the step that is best with it fixed, not one that assumes it moves.
    for (Eigen::Index i = 0; i < n; ++i) {
      if ((x[i] <= lower[i] && gradient[i] > 0) || (x[i] >= upper[i] && gradient[i] < 0)) {
        JtJ.row(i).setZero();
        JtJ.col(i).setZero();
        JtJ(i, i) = 1;
        gradient[i] = 0;
      }
    }
    bool improved = false;
    for (int attempt = 0; attempt < 20 && !improved; ++attempt) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * (JtJ.diagonal().array() + 1e-9).matrix();
      Eigen::VectorXd candidate = x - A.ldlt().solve(gradient);
      clamp(candidate);
      const Eigen::VectorXd candidate_r = residual(candidate);
      if (candidate_r.squaredNorm() < r.squaredNorm()) {
        improved = true;
        const bool converged = (candidate - x).norm() < 1e-12;
        x = candidate;
        r = candidate_r;
        lambda = std::max(lambda / 10, 1e-12);
        if (converged) return x;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;  // at a bound, or as close as the residual allows
  }
  return x;
}

}  // namespace sinew
