#pragma once
// The kinematic base moved by a motion's base (§6.4: the metacarpal and wrist move only by
// their animation).

#include <vector>

#include <Eigen/Geometry>

#include "lib/motion/vector_chain.h"
#include "lib/rig/rig.h"

namespace sinew {

// The pose of the rig's root at every frame of `motion`, following the motion's first chain:
// its start point (its first vector's pos) and, where the file carries it, its root frame
// R_WR, both relative to the motion's first frame, so the base starts at its rest pose
// wherever the capture stood:
//   X_W_root(f) = ΔX(f) · X_W_root(rest),  ΔX(f) = X_WR(f) · X_WR(0)⁻¹.
// A chain without a root frame moves the base without turning it. A motion without frames
// or chains, or a rig whose root is not kinematic, is an Error.
std::vector<Eigen::Isometry3d> base_poses_from_motion(const Rig& rig, const Motion& motion);

}  // namespace sinew
