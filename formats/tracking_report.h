#pragma once
// simulate's --report: how closely a replay tracks the motion it replayed (lib/training/
// tracking_error.h), as a small tab-separated text for people and Makefiles:
//
//   tracking error of the replay against MOTION, RMS over frames 2-N
//   what	rms	unit
//   mcp2	14.900	degrees     one line per joint bend, named by the joint it lies at
//   ...
//   distph2_tip	17.000	mm       with several chains, one line per chain's end, named by it
//   fingertip	17.000	mm         the chains' ends, together, in the world
//   fingertip_local	16.000	mm   the same from each chain's root, in its root frame
//   start_fingertip	0.000	mm    frame 1 (where the replay starts): the ends, in the world
//   start_bend	0.000	degrees      frame 1: the largest bend difference
//   reachable_fingertip	0.000	mm  the motion fitted onto the rig within its joint limits
//   reachable_bend	0.000	degrees      (IK, as the tracker follows it) against the motion
//   fingertip_to_reachable	17.000	mm  the replay against that fit
//   fingertip: in the world; ...   what the lines mean, in one line

#include <string>
#include <vector>

#include "lib/training/tracking_error.h"

namespace sinew {

// `chain_joints`: per chain, the rig joints it runs through, root first (the bends lie at
// the second and later ones); `chain_ends`: per chain, its end's name (an end effector's);
// `frames`: the frames compared; `motion`: the motion's name.
std::string format_tracking_report(const TrackingError& error,
                                   const std::vector<std::vector<std::string>>& chain_joints,
                                   const std::vector<std::string>& chain_ends, int frames,
                                   const std::string& motion);

}  // namespace sinew
