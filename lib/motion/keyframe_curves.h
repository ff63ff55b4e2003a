#pragma once
// Key-framed animation curves (glTF channels, FBX curves as assimp bakes them) and their
// sampling into a clip's frames.

#include <vector>

#include "lib/motion/skeleton_clip.h"

namespace sinew {

// One animated property of one joint: key times (s, increasing) and values, `width` numbers
// per key (3 for a translation or scale; 4 for a rotation, x, y, z, w, non-zero); with
// CubicSpline three elements per key: in-tangent, value, out-tangent (glTF's layout).
struct KeyframeCurve {
  enum class Path { Translation, Rotation, Scale };
  enum class Interpolation { Linear, Step, CubicSpline };
  int joint = 0;  // index into SkeletonClip::joints
  Path path = Path::Translation;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<double> times;
  std::vector<double> values;
  int width = 3;
};

// The curve's value at time `t` (s) set into `pose`: before the first key and after the last
// it holds its end values; Linear rotations slerp; CubicSpline is glTF's Hermite spline
// p = h00·v_k + h10·d·b_k + h01·v_(k+1) + h11·d·a_(k+1) (d the key interval), rotations
// normalised after.
void apply_curve(const KeyframeCurve& curve, double t, JointPose& pose);

// The clip `clip` (its joints, frame_time and one frame of rest poses, frames[0]) filled with
// one frame every clip.frame_time seconds from the curves' first key to their last, each
// frame the rest poses with the curves applied. More than kMaxFrames (frame_limit.h), or no
// curves, is a sinew::Error naming clip.source.
void sample_curves(SkeletonClip& clip, const std::vector<KeyframeCurve>& curves);

}  // namespace sinew
