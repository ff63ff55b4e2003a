#pragma once
// The pose differential of thesis §5.4.3.3–5.4.3.5 (eq. 5.12–5.29): how far apart two poses
// of a vector chain are, from the direction angles of corresponding vectors, in the world
// frame or in the chain root's local frame. pose-query uses it, and so do the training
// objectives. All angles are in radians; vectors may have any length but zero.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "lib/motion/vector_chain.h"

namespace sinew {

// eq. 5.13–5.19: the angles (θ, ω, φ) that `v` (any unit, any frame) makes with the x, y and
// z axes of its frame, each in [0, π]; θ = acos(x/|v|) and so on, computed as
// atan2(√(y² + z²), x), which is the same angle but exact near 0 and π. A zero vector is a
// sinew::Error.
Eigen::Vector3d direction_angles(const Eigen::Vector3d& v);

// eq. 5.20–5.21: (ε_θ, ε_ω, ε_φ) = angles_b − angles_a, for corresponding vectors.
inline Eigen::Vector3d angle_differences(const Eigen::Vector3d& angles_a,
                                         const Eigen::Vector3d& angles_b) {
  return angles_b - angles_a;
}

// eq. 5.22: ε_prime, the largest of the three differences. The thesis takes the signed
// maximum; sinew takes the largest magnitude, so that a pose cannot come out closer by
// differing in the negative direction.
inline double epsilon_prime(const Eigen::Vector3d& differences) {
  return differences.cwiseAbs().maxCoeff();
}

// ε_prime² of two vectors from their angles as three raw doubles each: the inner step of
// eq. 5.24, written for pose-query's scan over flat tables.
inline double epsilon_prime_squared(const double* angles_a, const double* angles_b) {
  double e = std::max({std::abs(angles_b[0] - angles_a[0]), std::abs(angles_b[1] - angles_a[1]),
                       std::abs(angles_b[2] - angles_a[2])});
  return e * e;
}

// eq. 5.23–5.24: ε_primeRMS, the root mean square of ε_prime over the n = p corresponding
// vectors of two chains, each given by its vectors' angles. Chains of different lengths or
// empty chains are a sinew::Error.
double rms_differential(const std::vector<Eigen::Vector3d>& angles_a,
                        const std::vector<Eigen::Vector3d>& angles_b);

// §5.4.3.4: two poses are the same when ε_primeRMS ≤ δ (the thesis: δ = 0.15 to compare
// chains, 0.015 to retrieve frames).
inline bool same_pose(double rms, double threshold) { return rms <= threshold; }

// eq. 5.25, replacing the cross products of eq. 5.27–5.29 (which are not orthonormal as
// printed): the basis matrix M_b of the local frame built from the root vector `v_R` (any
// unit, in W), its columns the basis vectors in W. Gram–Schmidt on v_R and a global axis:
//   e1 = v_R / |v_R|
//   a  = Y, or Z when |e1 · Y| > 0.95 (v_R within about 18° of ±Y)
//   e2 = (a − (a·e1) e1) / |a − (a·e1) e1|
//   e3 = e1 × e2
// so that the root vector is the local x axis and local y leans towards global Y. The roll
// about v_R follows the global axis: a chain turned about any axis other than Y compares
// equal only through its root frame (R_WR). A zero v_R is a sinew::Error.
Eigen::Matrix3d root_vector_basis(const Eigen::Vector3d& v_R);

// eq. 5.26: v_local = M_bᵀ v_global, for an orthonormal basis matrix M_b (columns in W).
inline Eigen::Vector3d to_local(const Eigen::Matrix3d& M_b, const Eigen::Vector3d& v_global) {
  return M_b.transpose() * v_global;
}

// Where the angles of a chain's vectors are measured (§5.4.3.5).
enum class PoseSpace {
  Global,           // in W, as eq. 5.13–5.19 state them
  LocalRootVector,  // in root_vector_basis(first vector)
  LocalRootFrame,   // in the root bone's frame R_WR (a sinew::Error where a chain has none)
};

// The basis matrix M_b of `space` for `chain`, its columns the local axes in W: identity
// (Global), root_vector_basis of the first vector (LocalRootVector), or R_WR (LocalRootFrame,
// an Error where the chain has none).
Eigen::Matrix3d chain_basis(const VectorChain& chain, PoseSpace space);

// The angles of every vector of `chain`, measured in `space`.
std::vector<Eigen::Vector3d> chain_angles(const VectorChain& chain, PoseSpace space);

// The angles of every vector of every chain of `frame`, chain after chain, appended to `out`.
void append_frame_angles(const MotionFrame& frame, PoseSpace space,
                         std::vector<Eigen::Vector3d>& out);

// ε_primeRMS between two chains (eq. 5.24) in `space`.
double chain_differential(const VectorChain& a, const VectorChain& b, PoseSpace space);

// For the motion variety penalty (§5.4.3.7, fig. 5.6): each segment measured in its parent
// segment's frame, so that a child moving under a still parent counts as movement. Segment
// 0 has no parent in the chain and is measured in W. The frame F_0 of segment 0 is R_WR
// where the chain has it, else root_vector_basis(v_0); segment i's frame is its parent's,
// carried along by the shortest rotation from v_(i−1) to v_i (F_i = R(v_(i−1) → v_i)·F_(i−1)),
// so that its roll follows the chain rather than a global axis. Returns the angles of v_0 in
// W, then of v_i in F_(i−1) for i ≥ 1.
std::vector<Eigen::Vector3d> chain_angles_in_parent_frames(const VectorChain& chain);

}  // namespace sinew
