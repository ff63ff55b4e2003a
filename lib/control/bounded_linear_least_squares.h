#pragma once
// Bounded-variable linear least squares: the static optimisation's problem every frame. Debian 12
// packages no QP or BVLS library (qpOASES, OSQP, quadprog, ProxSuite, HiGHS: none), and NLopt's
// bounded methods iterate towards the minimum where this problem's is found exactly in a few
// steps, so this is the active-set method of Stark & Parker (1995, BVLS; Lawson & Hanson's NNLS
// with two bounds) over Eigen's Householder QR.

#include <vector>

#include <Eigen/Core>
#include <Eigen/QR>

namespace sinew {

// The x minimising ‖A·x − b‖² with lower ≤ x ≤ upper (per component; ±infinity for none, lower ≤
// upper). A must have full column rank (the minimum is then one point). From `start` (#x)
// clamped to the bounds, which only decides how many steps it takes (a start near the minimum,
// with its variables on the minimum's bounds, the fewest): the variables at a bound stay there
// while the gradient presses them
// outward; the others take the least-squares solution with them fixed, stepping only as far as
// the first bound it crosses; a bound variable the gradient pulls inward (the largest pull
// first) is freed. Ends when no bound variable is pulled inward, or after 4·n + 20 steps (the
// round-off cycling of a degenerate problem), at the point reached. The same inputs give the
// same x, bit for bit.
Eigen::VectorXd bounded_linear_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                             const Eigen::VectorXd& lower,
                                             const Eigen::VectorXd& upper,
                                             const Eigen::VectorXd& start);

// The same, bit for bit, with its workspace kept from one solve to the next: once it has seen
// a problem's sizes (each count of free variables the active set passes through), a solve of
// that size allocates nothing. For a solve every frame (the static optimisation's).
class BoundedLinearLeastSquares {
 public:
  // x: the start (#A.cols()) in, the minimum out.
  void solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lower,
             const Eigen::VectorXd& upper, Eigen::VectorXd& x);

 private:
  // The least-squares point of A's free columns against rhs_, into y_ (what
  // A_free.householderQr().solve(rhs_) gives, in kept storage).
  void solve_free(const Eigen::MatrixXd& A);

  std::vector<bool> held_;          // per variable: held at its bound
  std::vector<Eigen::Index> free_;  // the others
  Eigen::VectorXd target_, rhs_, y_, c_, residual_, gradient_;
  struct FreeColumns {
    Eigen::MatrixXd A_free;
    Eigen::HouseholderQR<Eigen::MatrixXd> qr;
  };
  std::vector<FreeColumns> by_count_;  // per count of free variables (index count − 1)
};

}  // namespace sinew
