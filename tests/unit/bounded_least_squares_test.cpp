#include "lib/control/bounded_least_squares.h"

#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

using namespace sinew;

TEST_CASE("bounded least squares: the minimum inside, or on the bound that holds it",
          "[bounded_least_squares]") {
  // r(x) = (x0 − 2, 10·(x1 − x0²)): Rosenbrock's valley, its minimum at (2, 4).
  const Residual valley = [](const Eigen::VectorXd& x) {
    return Eigen::Vector2d(x[0] - 2, 10 * (x[1] - x[0] * x[0]));
  };
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd free = bounded_least_squares(
      valley, Eigen::Vector2d(0, 0), Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(inf, inf));
  CHECK(free[0] == Approx(2).margin(1e-9));
  CHECK(free[1] == Approx(4).margin(1e-9));
  // x0 ≤ 1: the bound holds it at 1, and x1 follows the valley to 1.
  const Eigen::VectorXd bounded = bounded_least_squares(
      valley, Eigen::Vector2d(0, 0), Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(1, inf));
  CHECK(bounded[0] == 1);
  CHECK(bounded[1] == Approx(1).margin(1e-9));
}

TEST_CASE("bounded least squares: a partial residual's Jacobian gives the same fit, bit for bit",
          "[bounded_least_squares]") {
  // Rows that depend on some entries only: r0 on x0, r1 on x1 and x2, r2 on x2.
  const auto row = [](const Eigen::VectorXd& x, Eigen::Index k) {
    switch (k) {
      case 0:
        return x[0] * x[0] - 2;
      case 1:
        return x[1] * x[2] - 3;
      default:
        return std::sin(x[2]) - 0.5;
    }
  };
  const Residual residual = [&](const Eigen::VectorXd& x) {
    return Eigen::Vector3d(row(x, 0), row(x, 1), row(x, 2));
  };
  const std::vector<std::vector<Eigen::Index>> moves = {{0}, {1}, {1, 2}};  // rows per entry
  int rows_evaluated = 0;
  const PartialResidual partial = [&](const Eigen::VectorXd& x, Eigen::Index i,
                                      Eigen::VectorXd& r) {
    for (const Eigen::Index k : moves[static_cast<std::size_t>(i)]) {
      r[k] = row(x, k);
      ++rows_evaluated;
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d start(1, 1, 0.2), lower(-inf, -inf, -inf), upper(inf, 2.5, inf);
  const Eigen::VectorXd full = bounded_least_squares(residual, start, lower, upper);
  const Eigen::VectorXd sparse = bounded_least_squares(residual, start, lower, upper, partial);
  CHECK(rows_evaluated > 0);
  REQUIRE(sparse.size() == 3);
  for (Eigen::Index i = 0; i < 3; ++i) CHECK(sparse[i] == full[i]);  // exactly
  CHECK(full[0] == Approx(std::sqrt(2.0)).margin(1e-9));
  CHECK(full[1] == 2.5);  // x1 x2 = 3 and sin x2 = 0.5 want x1 = 5.7: held at its bound
}
