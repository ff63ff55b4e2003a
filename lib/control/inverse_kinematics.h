#pragma once
// Capture → rig coordinates, every frame (OpenSim's inverse-kinematics step, for any
// skeleton): the rig's joint coordinates, and its base joints' where it has them, at which
// the rig's chains point as a captured motion's chains do. A capture of the rig's own
// skeleton, in any format and whatever its joints' frames, fits exactly (to rounding); a
// capture of another skeleton fits as well as the rig's joints and limits allow, and its
// residual says how well.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lib/control/rig_chain.h"
#include "lib/motion/rig_motion.h"
#include "lib/motion/vector_chain.h"
#include "lib/physics/physics_world.h"
#include "lib/rig/forward_kinematics.h"
#include "lib/rig/rig.h"

namespace sinew {

// The bounds of `coordinates` (rad or m): each axis's limits, ±infinity where it has none.
void coordinate_bounds(const Rig& rig, const std::vector<JointCoordinate>& coordinates,
                       Eigen::VectorXd& lower, Eigen::VectorXd& upper);

// Per coordinate of `coordinates`, whether it moves one of `chains`' bodies: those of the
// joints from the root down to each chain's last body.
std::vector<bool> coordinates_moving(const Rig& rig,
                                     const std::vector<JointCoordinate>& coordinates,
                                     const std::vector<RigChain>& chains);

// How far a fitted frame is from the captured one.
struct FitResidual {
  double rms_rad = 0;  // RMS over every vector of the chains of the angle between the captured and
                       // fitted directions
  double max_rad = 0;  // the largest of those angles
  // RMS over every point after each chain's root of the distance between the captured and
  // fitted points, each measured from its chain's root point (m): what a capture of another
  // size or standing elsewhere misses by.
  double points_rms_m = 0;
};

// The residual of the rig's chains `fitted` against `captured` (the same chains, in order,
// with the same vector counts).
FitResidual fit_residual(const std::vector<VectorChain>& captured,
                         const std::vector<VectorChain>& fitted);

struct IkFrame {
  JointCoordinates q;       // rig.joints' coordinates (forward_kinematics's shape)
  JointCoordinates q_base;  // rig.base_joints' (at rest where the root was held)
  FitResidual residual;
  std::optional<Eigen::Isometry3d> X_W_root;  // where the root was held (fit_rig_to_capture's
                                              // root_poses); else root_pose(q_base)
};

// Per frame of `capture` (chains in W), the coordinates at which the rig's chains through
// `chains` (rig joint names, root first, each as rig_motion_to_vectors resolves it: matched
// in order with the capture's chains, each with as many vectors) point in W as the captured
// ones do: every vector's unit direction, the root vector's included. Fitted: every coordinate
// that moves one of the chains, and every base joint coordinate (which turn the whole rig);
// the others stay 0. With several chains on a moving base (a whole hand), the base joints are
// fitted to the chains' root vectors first (they lie on the base), then each chain's own
// coordinates to its vectors, so that a chain the rig cannot reach costs only its own fit.
// Levenberg–Marquardt within the joints' limits (bounded_least_squares; the base joints, which
// only place the kinematic root, unbounded), the first frame from the rest pose, each later
// one from the frame before. The root of a rig without
// base joints stays at rest, so a capture that turns its root leaves that turn in the
// residual. `root_poses` (one per frame of `capture`, or none) holds the root where a replay
// puts it instead (base_poses_from_motion) and fits the joints' coordinates alone: the closest
// pose the replay can reach, where the base joints, fitted, would turn the whole rig towards a
// capture past its joints' limits. A chain count or vector count that differs, or a pose
// count, is an Error naming `source`.
std::vector<IkFrame> fit_rig_to_capture(const Rig& rig, const Motion& capture,
                                        const std::vector<std::vector<std::string>>& chains,
                                        const std::string& source,
                                        const std::vector<Eigen::Isometry3d>& root_poses = {});

// A fitted frame's joint coordinates as a vector (joint_coordinates(rig) order).
Eigen::VectorXd fitted_coordinates(const Rig& rig, const IkFrame& frame);

// The rig's pose at a fitted frame.
RigPose fitted_pose(const Rig& rig, const IkFrame& frame);

// The fitted coordinates as a table mocap-to-vectors --rig reads back (rig_motion_to_vectors):
// one row per frame at `frame_time` apart from 0, a column per coordinate of the rig's joints
// and then of its base joints, named "<joint>_<axis>" ("<joint>" for a one-axis joint whose
// name is its axis's or ends in "_<axis>": MyoHand's "pm2_flexion"), rotations in degrees.
CoordinateTable ik_table(const Rig& rig, const std::vector<IkFrame>& frames, double frame_time,
                         const std::string& source);

}  // namespace sinew
