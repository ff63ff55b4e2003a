#pragma once
// Levenberg–Marquardt within bounds: the fit behind a replay's start pose and the inverse
// kinematics of a capture (joint coordinates kept within their limits). Eigen's own
// LevenbergMarquardt (unsupported/) takes no bounds, and projecting its steps from outside
// loses its convergence guarantees as much as this does.

#include <functional>

#include <Eigen/Core>

namespace sinew {

using Residual = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
// For a Jacobian that evaluates only what a column needs: partial(x, i, r), with x differing
// from the current point in entry i alone and r the residual there, overwrites r's rows that
// x_i can change with their values at x. The rows it leaves would come out the same, bit for
// bit, so their differences are exactly zero either way (a finger's coordinate moves the
// vectors of its own chain, not the other fingers').
using PartialResidual = std::function<void(const Eigen::VectorXd&, Eigen::Index, Eigen::VectorXd&)>;

// Minimises ‖residual(x)‖² from `x`, each x_i kept within [lower_i, upper_i] (±infinity for
// none): a coordinate at a bound that the descent pushes outward is held there for the step,
// and every step is clamped to the bounds. A central-difference Jacobian (step 1e-7), the damping
// scaled by the diagonal of JᵀJ (Marquardt's), at most 100 iterations. Stops when the
// residual's largest component is ≤ 1e-12, a step moves x by less than 1e-12, or no damping
// lowers the residual (at a bound, or as close as the problem allows). The same inputs give
// the same x, bit for bit, with `partial` (its columns from the rows each entry moves) or
// without.
Eigen::VectorXd bounded_least_squares(const Residual& residual, Eigen::VectorXd x,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                      const PartialResidual& partial = {});

}  // namespace sinew
