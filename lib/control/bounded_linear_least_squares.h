#pragma once
// Bounded-variable linear least squares: the static optimisation's problem every frame. Debian 12
// packages no QP or BVLS library (qpOASES, OSQP, quadprog, ProxSuite, HiGHS: none), and NLopt's
// bounded methods iterate towards the minimum where this problem's is found exactly in a few
// steps, so this is the active-set method of Stark & Parker (1995, BVLS; Lawson & Hanson's NNLS
// with two bounds) over Eigen's Householder QR.

#include <Eigen/Core>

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

}  // namespace sinew
