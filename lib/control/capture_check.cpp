#include "lib/control/capture_check.h"

#include <cmath>
#include <cstdio>

#include "lib/control/inverse_kinematics.h"
#include "lib/control/rig_chain.h"
#include "lib/core/error.h"
#include "lib/motion/pose_differential.h"

namespace sinew {
namespace {

constexpr double kDegreesPerRadian = 180 / 3.14159265358979323846;

std::string degrees(double radians) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f°", radians * kDegreesPerRadian);
  return text;
}

// The chain with every vector and point in its local frame (chain_basis of `space`).
VectorChain in_local_frame(const VectorChain& chain, PoseSpace space) {
  const Eigen::Matrix3d M_b = chain_basis(chain, space);
  VectorChain local = chain;
  for (PoseVector& vector : local.vectors) {
    vector.coords = to_local(M_b, vector.coords);
    vector.pos = to_local(M_b, vector.pos);
  }
  local.endnode = to_local(M_b, local.endnode);
  return local;
}

// The rig's chains at the pose matching_coordinates fits to `frame`, against the frame's, both
// in their chains' local frames: R_WR where the frame's chain carries one, else the root
// vector's basis (as the fit compares them).
FitResidual local_fit_residual(const Rig& rig, const MotionFrame& frame) {
  const Eigen::VectorXd q = matching_coordinates(rig, frame);
  JointCoordinates joint_q = rest_coordinates(rig);
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    joint_q[coordinates[i].joint][coordinates[i].axis] = q[static_cast<Eigen::Index>(i)];
  const RigPose pose = forward_kinematics(rig, joint_q);
  const std::vector<RigChain> chains = rig_chains(rig);
  std::vector<VectorChain> captured, fitted;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    if (frame.chains[c].vectors.size() < 2) continue;  // the base's alone: no pose to fit
    const PoseSpace space =
        frame.chains[c].R_WR ? PoseSpace::LocalRootFrame : PoseSpace::LocalRootVector;
    captured.push_back(in_local_frame(frame.chains[c], space));
    fitted.push_back(
        in_local_frame(rig_vector_chain(chains[c], pose.X_WB, static_cast<int>(c)), space));
  }
  return fit_residual(captured, fitted);
}

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f mm", metres * 1000);
  return text;
}

}  // namespace

std::vector<std::string> check_capture_on_rig(const Rig& rig, const Motion& motion, StartPose start,
                                              const std::string& source,
                                              const std::string& fit_hint) {
  std::vector<std::string> warnings;
  if (motion.frames.empty()) return warnings;
  const MotionFrame& first = motion.frames.front();
  const std::string frame = "frame " + std::to_string(first.number) + ": ";
  const FitResidual fit = local_fit_residual(rig, first);
  bool root_frames = false;
  for (const VectorChain& chain : first.chains) root_frames = root_frames || chain.R_WR.has_value();
  if (root_frames) {
    // The same fit with the root frames left out: where it matches and the first did not, the
    // root frames are what disagree.
    MotionFrame without = first;
    for (VectorChain& chain : without.chains) chain.R_WR.reset();
    const FitResidual by_vector = local_fit_residual(rig, without);
    const double excess = (fit.max_rad - by_vector.max_rad) * kDegreesPerRadian;
    if (excess > kRootFrameWarnedDegrees) {
      const std::string message = frame + "measured in its root frames, the clip's first pose is " +
                                  degrees(fit.max_rad) + " from the nearest pose of rig '" +
                                  rig.name + "', without them " + degrees(by_vector.max_rad) +
                                  ": the root frames disagree with the rig's";
      // Refused by what the root frames cost, not by the fit's own miss: a clip past the rig's
      // joint limits misses by as much in either frame (MyoHand's little finger: 42.6° in its
      // root frames, 40.5° without, the root frames the rig's own).
      if (excess > kRootFrameRefusedDegrees) {
        throw Error({source, 0}, message + " (refused past " +
                                     degrees(kRootFrameRefusedDegrees / kDegreesPerRadian) +
                                     "): the capture's rest pose is not the rig's (a BVH whose "
                                     "root stands turned, another "
                                     "skeleton's bones); fit the capture onto the rig" +
                                     fit_hint);
      }
      warnings.push_back(Error({source, 0}, "warning: " + message).describe());
    }
  }
  if (start == StartPose::Captured && fit.max_rad * kDegreesPerRadian > kStartPoseWarnedDegrees) {
    warnings.push_back(
        Error(
            {source, 0},
            "warning: " + frame + "the replay's start pose misses the clip's first pose by up to " +
                degrees(fit.max_rad) + " (" + degrees(fit.rms_rad) +
                " RMS) in the chains' own frames, its points by " + millimetres(fit.points_rms_m) +
                " RMS: the clip's pose is past the rig's joint limits, or of another skeleton")
            .describe());
  }
  return warnings;
}

}  // namespace sinew
