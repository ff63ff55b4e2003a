#include "lib/control/bounded_linear_least_squares.h"

#include <limits>
#include <random>

#include <Eigen/QR>
#include <catch2/catch.hpp>

#include "lib/control/bounded_least_squares.h"

using namespace sinew;

namespace {

const double inf = std::numeric_limits<double>::infinity();

// The optimality conditions of the bounded problem at x: within the bounds, the gradient of
// ‖A·x − b‖² zero where x is free, pressing outward where it sits on a bound.
void check_optimal(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lower,
                   const Eigen::VectorXd& upper, const Eigen::VectorXd& x) {
  const Eigen::VectorXd gradient = A.transpose() * (A * x - b);
  const double tolerance = 1e-9 * A.norm() * (A.norm() + b.norm());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    INFO("variable " << i << ": x " << x[i] << ", gradient " << gradient[i]);
    CHECK(x[i] >= lower[i]);
    CHECK(x[i] <= upper[i]);
    if (x[i] > lower[i] && x[i] < upper[i]) CHECK(std::abs(gradient[i]) <= tolerance);
    if (x[i] == lower[i] && x[i] < upper[i]) CHECK(gradient[i] >= -tolerance);
    if (x[i] == upper[i] && x[i] > lower[i]) CHECK(gradient[i] <= tolerance);
  }
}

}  // namespace

TEST_CASE("bounded linear least squares: the minimum held by the bounds it presses on",
          "[bounded_linear_least_squares]") {
  // ‖x − (2, −1, 0.5)‖² within [0, 1]³: (1, 0, 0.5).
  const Eigen::VectorXd x = bounded_linear_least_squares(
      Eigen::MatrixXd::Identity(3, 3), Eigen::Vector3d(2, -1, 0.5), Eigen::Vector3d::Zero(),
      Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero());
  CHECK(x[0] == 1);
  CHECK(x[1] == 0);
  CHECK(x[2] == Approx(0.5).margin(1e-15));
  // Without bounds: the least-squares solution itself.
  const Eigen::Matrix<double, 3, 2> A =
      (Eigen::Matrix<double, 3, 2>() << 1, 0, 0, 1, 1, 1).finished();
  const Eigen::VectorXd unbounded =
      bounded_linear_least_squares(A, Eigen::Vector3d(1, 2, 4), Eigen::Vector2d(-inf, -inf),
                                   Eigen::Vector2d(inf, inf), Eigen::Vector2d::Zero());
  // Its QR solve is Eigen's HouseholderQR::solve, bit for bit (in storage it keeps).
  const Eigen::VectorXd expected =
      Eigen::MatrixXd(A).householderQr().solve(Eigen::VectorXd(Eigen::Vector3d(1, 2, 4)));
  CHECK(unbounded == expected);
}

TEST_CASE(
    "bounded linear least squares: optimal on random problems of the static optimisation's "
    "form, and never worse than Levenberg-Marquardt",
    "[bounded_linear_least_squares]") {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  BoundedLinearLeastSquares kept;  // one workspace for every problem, of every size
  for (int problem = 0; problem < 200; ++problem) {
    // [I; w·G] a = [0; w·τ] over activations in [0, 1] and slacks bounded on one side, as the
    // tracker builds it (w as its default's square root, 1e4).
    const int muscles = 3 + problem % 9, coordinates = 2 + problem % 5, slacks = problem % 3;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(muscles + coordinates, muscles + slacks);
    A.topLeftCorner(muscles, muscles).setIdentity();
    for (int i = 0; i < coordinates; ++i) {
      for (int m = 0; m < muscles; ++m) A(muscles + i, m) = 1e4 * uniform(random);
    }
    Eigen::VectorXd b = Eigen::VectorXd::Zero(muscles + coordinates);
    for (int i = 0; i < coordinates; ++i) b[muscles + i] = 1e4 * 2 * uniform(random);
    Eigen::VectorXd lower = Eigen::VectorXd::Zero(muscles + slacks);
    Eigen::VectorXd upper = Eigen::VectorXd::Ones(muscles + slacks);
    for (int j = 0; j < slacks; ++j) {
      A(muscles + j, muscles + j) = -1e4;
      // ≤ 0 (a lower limit's) or ≥ 0 (an upper's)
      lower[muscles + j] = j % 2 ? 0 : -inf;
      upper[muscles + j] = j % 2 ? inf : 0;
    }
    INFO("problem " << problem);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(muscles + slacks);
    const Eigen::VectorXd x = bounded_linear_least_squares(A, b, lower, upper, zero);
    check_optimal(A, b, lower, upper, x);
    // From anywhere else (the tracker starts from the frame before's): the same minimum.
    Eigen::VectorXd elsewhere(muscles + slacks);
    for (Eigen::Index i = 0; i < elsewhere.size(); ++i) elsewhere[i] = 2 * uniform(random);
    const Eigen::VectorXd warm = bounded_linear_least_squares(A, b, lower, upper, elsewhere);
    check_optimal(A, b, lower, upper, warm);
    CHECK((warm - x).lpNorm<Eigen::Infinity>() <= 1e-9);
    const Residual residual = [&A, &b](const Eigen::VectorXd& y) {
      return Eigen::VectorXd(A * y - b);
    };
    const Eigen::VectorXd lm =
        bounded_least_squares(residual, Eigen::VectorXd::Zero(muscles + slacks), lower, upper);
    CHECK((A * x - b).squaredNorm() <= (A * lm - b).squaredNorm() * (1 + 1e-9) + 1e-12);
    // The same inputs, the same bits, and with a workspace kept from problems of other sizes.
    CHECK(bounded_linear_least_squares(A, b, lower, upper, zero) == x);
    Eigen::VectorXd kept_x = zero;
    kept.solve(A, b, lower, upper, kept_x);
    CHECK(kept_x == x);
  }
}
