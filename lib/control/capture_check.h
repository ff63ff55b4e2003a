#pragma once
// Whether a captured motion's chains fit a rig, checked before a replay or a training uses
// them: refused where they cannot mean the rig's pose, warned of where they fit less than
// well, never guessed at silently.

#include <string>
#include <vector>

#include "lib/control/start_pose.h"
#include "lib/motion/vector_chain.h"
#include "lib/rig/rig.h"

namespace sinew {

// Bounds of the checks, in degrees (the largest direction missed): root frames that cost the
// fit more than the second are warned of, and refused where they cost it more than the first;
// a start pose that misses the clip's first frame by more than the third is warned of.
constexpr double kRootFrameRefusedDegrees = 20;
constexpr double kRootFrameWarnedDegrees = 2;
constexpr double kStartPoseWarnedDegrees = 1;

// The checks of `motion` (from `source`) against the rig's chains (rig_chains, matched in
// order), on its first frame, through the start-pose fit (matching_coordinates):
// - root frames: the fit in the chains' root frames against the same fit without them (in
//   the root vectors' bases). Where the first misses by more than the second, the capture's
//   rest pose is not the rig's (a BVH whose root stands turned, another skeleton's bones) and
//   every comparison in root frames would be off: by more than kRootFrameRefusedDegrees an Error
//   saying so and how to fit the capture onto the rig (`fit_hint`, the caller's words for it:
//   ": mocap-to-vectors CAPTURE --rig RIG"), else a warning;
// - the start pose (`start` Captured): how far the rig's chains at the fitted pose miss the
//   frame's in the chains' own frames, warned of past kStartPoseWarnedDegrees (the clip's
//   first pose beyond the rig's joint limits, another skeleton).
// Returns the warnings, each "source: warning: ...".
std::vector<std::string> check_capture_on_rig(const Rig& rig, const Motion& motion, StartPose start,
                                              const std::string& source,
                                              const std::string& fit_hint = "");

}  // namespace sinew
