#pragma once
// The kinematic base moved by a motion's base (§6.4: the metacarpal and wrist move only by
// their animation).

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/motion/vector_chain.h"
#include "lib/rig/rig.h"

namespace sinew {

// What the motion's first chain is measured from.
enum class BaseReference {
  // The motion's first frame: a capture of another skeleton, standing anywhere. The base
  // starts at its rest pose and follows the capture's changes.
  FirstFrame,
  // The rig's own chain at rest: a capture made from this rig (mocap-to-vectors --rig on its
  // joint angles, base joints included), whose first chain is the rig's end-effector chain.
  // The base goes where the capture has it.
  RigRest,
  // None: the base stays at rest whatever the motion (a rig whose root is welded to the world in
  // its model, as MyoHand's forearm: the capture's wrist is the rig's own joints then).
  Fixed,
};

// The pose of the rig's root at every frame of `motion`, following the motion's first chain:
// its start point (its first vector's pos) and, where the file carries it, its root frame
// R_WR:
//   X_W_root(f) = ΔX(f) · X_W_root(rest),  ΔX(f) = X_WR(f) · X_WR(ref)⁻¹,
// X_WR(ref) the chain's frame in the motion's first frame (FirstFrame), or the rig's own
// chain's at rest (RigRest): its first joint's origin, in the frame of the body the chain's
// first vector lies on. A chain without a root frame moves the base without
// turning it. A motion without frames or chains, a rig whose root is not kinematic, or
// RigRest for a rig without an end effector, is an Error.
std::vector<Eigen::Isometry3d> base_poses_from_motion(
    const Rig& rig, const Motion& motion, BaseReference reference = BaseReference::FirstFrame);

// Where a replay of `motion` holds the rig's root, frame by frame: base_poses_from_motion for a
// kinematic root, none (at rest) for another or with BaseReference::Fixed.
std::vector<Eigen::Isometry3d> replay_base_poses(const Rig& rig, const Motion& motion,
                                                 BaseReference reference);

// "first-frame", "rig-rest" or "fixed", as options spell them, and back (false for another name).
std::string base_reference_name(BaseReference reference);
bool parse_base_reference(const std::string& text, BaseReference& reference);
std::vector<std::string> base_reference_names();  // every name, for an option's choices

}  // namespace sinew
