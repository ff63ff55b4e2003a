#pragma once
// How well a simulated motion reproduces a captured one (§5.4.3): four error terms, each ≥ 0
// and 0 for a perfect copy, weighted and summed into the error E; the fitness is −E (≤ 0,
// higher is better, as in fig. 6.11 where "higher fitness nears 0").
//
//   pose          eq. 5.24 per frame: ε_primeRMS between the simulated and captured chains in
//                 the chain's local frame (§5.4.3.5), over the vectors after the root (the root
//                 vector sets the frame), averaged over the frames after the first; rad
//   end effector  eq. 5.30–5.32 per frame: ξ_mag + ξ_dir for the vector E from the chain's
//                 second point (the MCP) to its end; ξ_mag compares |E| as a fraction of the
//                 chain's length from that point (so that hands of other sizes compare), ξ_dir
//                 is eq. 5.24 for that one vector in the local frame; averaged; rad-like
//   variety       §5.4.3.7: the thesis subtracts the accumulated movement
//                 ξ_accum = Σ_f (P_(f+d) − P_f) (eq. 5.34, every segment in its parent's frame,
//                 fig. 5.6) from the error (eq. 5.35), which makes the fitness signed and
//                 rewards any jitter. sinew penalises only missing movement: with M the mean of
//                 ε_primeRMS(P_f, P_(f+d)) over the clip, the penalty is max(0, M_captured −
//                 M_simulated); a controller that holds one pose pays M_captured; rad
//   velocity      §6.5's proposed velocity map: per frame and vector after the root, the
//                 change of its unit direction in the local frame over one frame, divided by
//                 the frame time; the RMS of the difference between simulated and captured, over
//                 vectors and frames; rad/s
//
// A replay that blows up scores every term at its bound: π, π + 1, M_captured, and 2 / frame
// time (a unit vector's change is at most 2).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/motion/pose_differential.h"
#include "lib/motion/vector_chain.h"

namespace sinew {

struct ObjectiveWeights {
  double pose = 1;
  double end_effector = 0;
  double variety = 1;
  double velocity = 0;
  double effort = 0;
};

struct ObjectiveSettings {
  ObjectiveWeights weights;
  PoseSpace space = PoseSpace::LocalRootFrame;  // the pose's and end effector's local frame
  int variety_offset = 1;                       // d of eq. 5.34, frames
};

// The terms, in the order of objective_term_names(). `effort` is the replay's, not the
// motion's: the mean of a² over the muscles and frames (so that fidelity is not bought with
// flexors and extensors held high together); the trainer sets it (1 for a blow-up).
struct ObjectiveTerms {
  double pose = 0, end_effector = 0, variety = 0, velocity = 0, effort = 0;
  std::vector<double> values() const { return {pose, end_effector, variety, velocity, effort}; }
};
// "pose", "end-effector", "variety", "velocity", "effort".
const std::vector<std::string>& objective_term_names();

// eq. 5.24 over the vectors after the root: ε_primeRMS between two chains' local angles
// (#vectors each, rad, as chain_angles gives them).
double pose_error(const std::vector<Eigen::Vector3d>& angles_captured,
                  const std::vector<Eigen::Vector3d>& angles_simulated);

// eq. 5.30–5.32: ξ_tot = ξ_mag + ξ_dir for the captured end-effector vector E_m and the
// simulated E_d (any length unit, in the same local frame), each with the length of its chain
// from the MCP (`reach_m`, `reach_d`, same unit, > 0): ξ_mag = abs(|E_m|/reach_m − |E_d|/reach_d)
// (eq. 5.30, as fractions of the reach), ξ_dir = ε_prime of their direction angles (eq. 5.31,
// eq. 5.24 for one vector).
double end_effector_error(const Eigen::Vector3d& E_m, double reach_m, const Eigen::Vector3d& E_d,
                          double reach_d);

// eq. 5.34 as a mean: the movement of a motion, mean over f of ε_primeRMS between the
// parent-frame angles (chain_angles_in_parent_frames, vectors after the root) of frames f and
// f + d; `angles` is [frame][vector]. Fewer than d + 1 frames move by 0.
double mean_movement(const std::vector<std::vector<Eigen::Vector3d>>& angles, int d);

// §5.4.3.7, eq. 5.35 without its sign: the missing movement, max(0, captured − simulated).
double variety_penalty(double captured_movement, double simulated_movement);

// The captured motion's part of the objective, computed once per clip; scores simulated
// motions of the same chains.
class MotionObjective {
 public:
  // `captured`: at least two frames. `frame_time` (s) where the motion does not say. A space
  // the chains do not support (root-frame without <rootframe>) is an Error.
  MotionObjective(const Motion& captured, const ObjectiveSettings& settings, double frame_time);

  // The terms for `simulated` ([frame][chain], the same frame count and chains as the
  // captured motion; frame 0 is their common start).
  ObjectiveTerms terms(const std::vector<std::vector<VectorChain>>& simulated) const;
  // The terms of a replay that blew up.
  ObjectiveTerms failure_terms() const;
  // E = Σ weight · term.
  double error(const ObjectiveTerms& terms) const;

  int frames() const { return static_cast<int>(captured_.size()); }
  const ObjectiveSettings& settings() const { return settings_; }

 private:
  // Per frame, the numbers the terms compare, for every chain of a motion.
  struct FrameMeasures {
    std::vector<std::vector<Eigen::Vector3d>> pose_angles;  // [chain][vector after root], local
    std::vector<std::vector<Eigen::Vector3d>>
        parent_angles;  // [chain][vector after root], parent frames
    std::vector<std::vector<Eigen::Vector3d>>
        directions;                             // [chain][vector after root], unit, local
    std::vector<Eigen::Vector3d> end_effector;  // [chain], local
    std::vector<double> reach;                  // [chain]
  };
  FrameMeasures measure(const std::vector<VectorChain>& chains) const;
  static double movement(const std::vector<FrameMeasures>& frames, int d);

  ObjectiveSettings settings_;
  double frame_time_;
  std::vector<FrameMeasures> captured_;
  double captured_movement_ = 0;
};

}  // namespace sinew
