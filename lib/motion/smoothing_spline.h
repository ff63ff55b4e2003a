#pragma once
// A cubic smoothing spline through equally spaced samples (Reinsch 1967; Green & Silverman,
// "Nonparametric regression and generalized linear models", §2.3): the natural cubic f that
// minimises Σ (y_i − f(t_i))² + λ ∫ f''(t)² dt, and its first and second derivatives, for the
// joint angles of a capture whose rates and accelerations the tracker needs. Raw differences
// of captured angles amplify their noise by 1/h and 1/h²; the spline's penalty damps motion
// faster than its cutoff instead.

#include <vector>

namespace sinew {

class SmoothingSpline {
 public:
  // Through `values` (at least 2) at t_i = i·step (step > 0), as smooth as a low-pass filter
  // of `cutoff_hz` (> 0): λ = 1 / (step · (2π·cutoff)⁴), which halves the amplitude of motion at
  // the cutoff frequency (the smoother's gain is 1 / (1 + λ·step·ω⁴)). Bad arguments are an Error.
  SmoothingSpline(const std::vector<double>& values, double step, double cutoff_hz);

  // f, f' and f'' at time t (clamped to [0, (n − 1)·step]).
  double value(double t) const;
  double rate(double t) const;
  double acceleration(double t) const;

 private:
  // The interval [t_i, t_(i+1)] of t, and where in it (u in [0, 1]).
  void locate(double t, int& i, double& u) const;
  double step_;
  std::vector<double> g_;      // the fitted values at the knots
  std::vector<double> gamma_;  // the second derivatives at the knots (0 at the ends: natural)
};

}  // namespace sinew
