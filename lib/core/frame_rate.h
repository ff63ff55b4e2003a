#pragma once
// The frame rate a motion is taken to have where nothing gives one (a .vec without a frame
// time, key-framed curves sampled, a replay without a motion): the one home of that default.

#include <optional>

namespace sinew {

inline constexpr double kDefaultFrameRate = 30;  // frames per second

// The time between frames of a motion whose frame time is `frame_time` where known, s.
inline double frame_time_or_default(std::optional<double> frame_time) {
  return frame_time.value_or(1 / kDefaultFrameRate);
}

}  // namespace sinew
