#pragma once
// How closely a replay tracks the captured clip, in the units people read: per joint the RMS
// difference of the joint's bend in degrees, and the fingertip's RMS distance in mm. A
// joint's bend is the angle between the two bone vectors that meet at it (the chain's vectors
// i − 1 and i), which the capture and the rig both have whatever their joints' axes; the
// fingertip is the chain's end point, in the world frame the rig and the capture share, and
// also measured from the chain's root point in its root frame (R_WR where both chains carry
// one, else the root vector's basis), which a capture of another skeleton, standing
// elsewhere in its world, is judged by.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/motion/vector_chain.h"
#include "lib/simulation/object_error.h"

namespace sinew {

// How the tracker (computed muscle control) fared over a replay.
struct TrackerSummary {
  double needed_torque_rms = 0;  // N·m, over frames: what the motion needed
  double unmet_torque_rms = 0;   // N·m: what the muscles could not give
  int frames_unmet = 0;          // frames whose unmet torque passes a tenth of the needed
  int frames = 0;
  double saturated_mean = 0;  // muscles at activation 1, per frame
};

// The capture fitted onto the rig within its joint limits (inverse kinematics, frame by frame,
// the root where the replay holds it: what the tracker follows): how far the fit is from the
// capture, the part the rig's joints cannot reach, and how far the replay is from the fit,
// the replay's own part. (The fit matches directions, so a replay may come a little closer to
// the capture's fingertip than the fit does.)
struct ReachableError {
  double fingertip_rms_mm = 0;         // the fit's ends against the capture's
  double bend_max_rms_degrees = 0;     // the fit's largest RMS bend difference
  double replay_fingertip_rms_mm = 0;  // the replay's ends against the fit's
};

struct TrackingError {
  std::vector<double>
      joint_rms_degrees;  // per chain point between two vectors (MCP, PIP, DIP), chains in order
  double fingertip_rms_mm = 0;                 // over every chain's end
  std::vector<double> chain_fingertip_rms_mm;  // per chain, its end's
  double fingertip_local_rms_mm = 0;  // over every chain's end, from its root, in its root frame
  // Frame 1, where the replay starts: the ends' RMS distance (in the world), and the largest
  // difference of a bend.
  double start_fingertip_mm = 0;
  double start_bend_max_degrees = 0;
  double mean_activation = 0;  // the effort: every muscle's activation, averaged over the frames
  std::optional<TrackerSummary> tracker;          // where the tracker drove the muscles
  std::optional<ReachableError> reachable;        // where the capture was fitted onto the rig
  std::optional<ObjectError> object;              // where the replay held a grasp's object
  std::optional<double> fingertip_after_push_mm;  // fingertip_rms_mm from a push on
};

// The mean of every activation of every frame (0 for none), or of their squares (`power` 2:
// the objective's effort term).
double mean_activation(const std::vector<Eigen::VectorXd>& activations, int power = 1);

// The bend at every inner point of `chain`, rad: the angle between vectors i − 1 and i.
std::vector<double> chain_bends(const VectorChain& chain);

// The tracking error of `simulated` ([frame][chain]) against `captured` (the same frames and
// chains), over the frames after the first (their common start), and at the first.
TrackingError tracking_error(const Motion& captured,
                             const std::vector<std::vector<VectorChain>>& simulated);

// The same frames' ReachableError: `fitted` is the rig's chains at the fit of `captured`.
ReachableError reachable_error(const Motion& captured, const Motion& fitted,
                               const std::vector<std::vector<VectorChain>>& simulated);

}  // namespace sinew
