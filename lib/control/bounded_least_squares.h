#pragma once
// Levenberg–Marquardt within bounds: the fit behind a replay's start pose and the inverse
// kinematics of a capture (joint coordinates kept within their limits). Eigen's own
// LevenbergMarquardt (unsupported/) takes no bounds, and projecting its steps from outside
// loses its convergence guarantees as much as this does.

#include <functional>

#include <Eigen/Core>

namespace sinew {

using Residual = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

// Minimises ‖residual(x)‖² from `x`, each x_i kept within [lower_i, upper_i] (±infinity for
// none): a coordinate at a bound that the descent pushes outward is held there for the step,
// and every step is clamped to the bounds. A central-difference Jacobian (step 1e-7), the damping
// scaled by the diagonal of JᵀJ (Marquardt's), at most 100 iterations. Stops when the
// residual's largest component is ≤ 1e-12, a step moves x by less than 1e-12, or no damping
// lowers the residual (at a bound, or as close as the problem allows). The same inputs give
// the same x, bit for bit.
Eigen::VectorXd bounded_least_squares(const Residual& residual, Eigen::VectorXd x,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

}  // namespace sinew
