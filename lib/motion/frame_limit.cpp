#include "lib/motion/frame_limit.h"

#include <cstdio>

namespace sinew {

void check_frame_count(double frames, double seconds, double frames_per_second,
                       const SourceLocation& source) {
  if (frames <= kMaxFrames) return;
  char text[160];
  std::snprintf(text, sizeof text,
                "%g s at %g frames per second is %.3g frames, more than the %.0f a motion holds",
                seconds, frames_per_second, frames, kMaxFrames);
  throw Error(source, text);
}

}  // namespace sinew
