#pragma once
// The most frames a motion or a replay holds, however it is made (sampled from keyframes,
// resampled to another frame rate, simulated for a duration): 10 million, 93 hours at 30
// frames per second, so that a rate or duration typed wrong is an error at once rather than
// hours of work and gigabytes. A replay's memory is bounded too, by the rig's size
// (lib/simulation/simulate.h, check_replay_memory: 8 GiB, about 5 kB a frame of a finger).

#include <string>

#include "lib/core/error.h"

namespace sinew {

constexpr double kMaxFrames = 10'000'000;

// An Error (at `source`) where `frames`, the count `seconds` at `frames_per_second` makes, is
// more than kMaxFrames or not a number.
void check_frame_count(double frames, double seconds, double frames_per_second,
                       const SourceLocation& source = {});

}  // namespace sinew
