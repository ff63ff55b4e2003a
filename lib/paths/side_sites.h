#pragma once
// Where each joint wrap's side site goes (JointWrap::toward_side): the MJCF export writes it,
// and the wrapped model, which wraps as MuJoCo does (joint_wrap.h), takes the way round from it.
// MuJoCo's rule takes the pair of tangents whose touching points' middle lies more towards the
// side site, which takes the long way round where the long way's two touching points lie nearly
// opposite; with the side site towards the rest line's point nearest the axis that happens
// within some joints' ranges (on the sample, two extensors turn the MCP the wrong way between
// about 5° and 18° of flexion). So where it would, the side site is turned about the axis by
// the least of ±5°, ±10°, ..., ±60° with which MuJoCo's rule takes the short way at every
// sampled pose of the joint (its rotations over their ranges, unlimited ones over ±90°) and
// wraps at the same poses; where no turn does, it stays.

#include "lib/paths/muscle_paths.h"
#include "lib/rig/rig.h"

namespace sinew {

// The paths the wrapped model walks (and the MJCF export, its counterpart): muscle_paths, with
// the side sites placed as above.
MusclePaths wrapped_muscle_paths(const Rig& rig);

}  // namespace sinew
