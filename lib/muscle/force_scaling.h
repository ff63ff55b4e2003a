#pragma once
// The force scaling muscle model (§4.3.4, §5.6): a muscle's force is its activation times a
// user-given magnitude, applied along directions that the locator layout alone decides.
// One function per equation, inline: the muscle models call them dozens of times a step.

#include <Eigen/Core>

namespace sinew {
namespace detail {

// The unit vector from a to b, or zero when they (nearly) coincide.
inline Eigen::Vector3d unit_from_to(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  return length > 1e-12 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::Zero();
}

}  // namespace detail

// eq. 5.40: τ_i(t) = a_i(t)·|F|. The tension of muscle i (N) at activation a ∈ [0, 1] and force
// magnitude |F| (N). Linear in a, so scaling |F| retimes a motion (§6.4.1.2).
inline double muscle_tension(double activation, double force_magnitude) {
  return activation * force_magnitude;
}

// eq. 4.11: |F_m| = a_1·F + a_2·F + … + a_n·F, the force of a muscle group summed over its n
// strands. sinew drives a group's strands with one activation and splits F equally between
// them, so each strand carries `group_tension` / n and the strands add up to a·F.
inline double strand_tension(double group_tension, int strand_count) {
  return group_tension / strand_count;
}

// eq. 4.10: V = t̂ + n̂, the unit tangent from a locator towards the preceding one on the path
// (m, any frame; both points in it). Coincident points give no tangent (zero).
inline Eigen::Vector3d tangent_to_preceding(const Eigen::Vector3d& p_locator,
                                            const Eigen::Vector3d& p_preceding) {
  return detail::unit_from_to(p_locator, p_preceding);
}

// eq. 4.12: F_s = a·|F_m|·(n̂ + t̂), the thesis's force at one locator: `tension` (a·|F_m|, N)
// along the sum of the locator's unit outward normal n̂ and its unit tangent t̂ (zero at the
// origin, which has no preceding locator). Result in the frame of n̂ and t̂, N.
inline Eigen::Vector3d thesis_locator_force(double tension, const Eigen::Vector3d& normal,
                                            const Eigen::Vector3d& tangent) {
  return tension * (normal + tangent);
}

// The via-point model's force on the segment's far end: `tension` (N) pulling the point p_to
// towards p_from (m, any frame). The near end gets the opposite force. Coincident points: zero.
inline Eigen::Vector3d via_point_pull(double tension, const Eigen::Vector3d& p_from,
                                      const Eigen::Vector3d& p_to) {
  // One division, not a unit vector's three and a product: this runs for every segment at
  // every physics step.
  const Eigen::Vector3d d = p_from - p_to;
  const double length = d.norm();
  return length > 1e-12 ? Eigen::Vector3d((tension / length) * d) : Eigen::Vector3d::Zero();
}

}  // namespace sinew
