#include "lib/motion/smoothing_spline.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "lib/core/error.h"

namespace sinew {

SmoothingSpline::SmoothingSpline(const std::vector<double>& values, double step, double cutoff_hz)
    : step_(step), g_(values), gamma_(values.size(), 0.0) {
  if (values.size() < 2) throw Error("a smoothing spline needs at least two values");
  if (!(step > 0) || !(cutoff_hz > 0))
    throw Error("a smoothing spline needs a positive step and cutoff");
  const int n = static_cast<int>(values.size());
  if (n < 3) return;  // a straight line: nothing to smooth
  const double omega = 2 * std::acos(-1.0) * cutoff_hz;
  const double lambda = 1 / (step * std::pow(omega, 4));
  // Q (n × (n − 2)): the second differences; R ((n − 2) × (n − 2)): tridiagonal.
  const double h = step;
  std::vector<Eigen::Triplet<double>> q, r;
  for (int j = 0; j < n - 2; ++j) {
    q.emplace_back(j, j, 1 / h);
    q.emplace_back(j + 1, j, -2 / h);
    q.emplace_back(j + 2, j, 1 / h);
    r.emplace_back(j, j, 2 * h / 3);
    if (j + 1 < n - 2) {
      r.emplace_back(j, j + 1, h / 6);
      r.emplace_back(j + 1, j, h / 6);
    }
  }
  Eigen::SparseMatrix<double> Q(n, n - 2), R(n - 2, n - 2);
  Q.setFromTriplets(q.begin(), q.end());
  R.setFromTriplets(r.begin(), r.end());
  const Eigen::Map<const Eigen::VectorXd> y(values.data(), n);
  const Eigen::SparseMatrix<double> A = R + lambda * Eigen::SparseMatrix<double>(Q.transpose() * Q);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
    throw Error("the smoothing spline's system could not be solved");
  const Eigen::VectorXd gamma = solver.solve(Q.transpose() * y);
  const Eigen::VectorXd g = y - lambda * (Q * gamma);
  for (int i = 0; i < n; ++i) g_[i] = g[i];
  for (int j = 0; j < n - 2; ++j) gamma_[j + 1] = gamma[j];
}

void SmoothingSpline::locate(double t, int& i, double& u) const {
  const int last = static_cast<int>(g_.size()) - 1;
  const double x = std::clamp(t / step_, 0.0, static_cast<double>(last));
  i = std::min(static_cast<int>(std::floor(x)), last - 1);
  u = x - i;
}

// On [t_i, t_(i+1)], with u = (t − t_i)/h: f = (1−u)·g_i + u·g_(i+1)
//   − h²/6 · u(1−u) · ((2−u)·γ_i + (1+u)·γ_(i+1)).
double SmoothingSpline::value(double t) const {
  int i = 0;
  double u = 0;
  locate(t, i, u);
  const double h = step_;
  return (1 - u) * g_[i] + u * g_[i + 1] -
         h * h / 6 * u * (1 - u) * ((2 - u) * gamma_[i] + (1 + u) * gamma_[i + 1]);
}

double SmoothingSpline::rate(double t) const {
  int i = 0;
  double u = 0;
  locate(t, i, u);
  const double h = step_;
  return (g_[i + 1] - g_[i]) / h -
         h / 6 * ((2 - 6 * u + 3 * u * u) * gamma_[i] + (1 - 3 * u * u) * gamma_[i + 1]);
}

double SmoothingSpline::acceleration(double t) const {
  int i = 0;
  double u = 0;
  locate(t, i, u);
  return (1 - u) * gamma_[i] + u * gamma_[i + 1];
}

}  // namespace sinew
