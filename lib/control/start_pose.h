#pragma once
// Where a replay starts: the rig in the pose of the captured clip's first frame, so that the
// muscles track the clip from its start instead of catching up from the rest pose (MyoDM's
// grasps begin with the index MCP bent 25–50°).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/motion/vector_chain.h"
#include "lib/rig/rig.h"

namespace sinew {

// How a replay of a captured clip starts (simulate, train-controller `--start`).
enum class StartPose {
  Rest,      // the rig's rest pose, at rest
  Captured,  // the pose of the clip's first frame (matching_coordinates), at rest
};
std::string start_pose_name(StartPose start);
bool parse_start_pose(const std::string& text, StartPose& start);
std::vector<std::string> start_pose_names();  // every name, for an option's choices

// The joint coordinates (joint_coordinates(rig) order) at which the rig's chains
// (rig_chains, matched in order with `frame`'s) point as the frame's do: every vector after
// the root, compared as a unit direction in its chain's local frame (the root frame where the
// frame's chain carries one, else the root vector's), so that the base's own pose does not
// matter. Levenberg–Marquardt from the rest pose, each coordinate kept within its limits,
// chains that share no coordinate (a hand's fingers) each fitted alone over its own;
// coordinates no chain depends on stay 0, and a frame within 1e-6 of the rest pose's
// directions gives 0 exactly. A chain of the frame with its root vector alone (a motion that
// moves only the base) matches nothing; fewer chains than the rig's, or a chain of another
// vector count, is an Error.
Eigen::VectorXd matching_coordinates(const Rig& rig, const MotionFrame& frame);

// The joint coordinates a replay of a clip whose first frame is `frame` starts at: `start`'s
// (matching_coordinates for Captured), or empty for Rest (the world's rest pose).
Eigen::VectorXd start_coordinates(const Rig& rig, const MotionFrame& frame, StartPose start);

}  // namespace sinew
