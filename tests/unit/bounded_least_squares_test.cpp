#include "lib/control/bounded_least_squares.h"

#include <limits>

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
