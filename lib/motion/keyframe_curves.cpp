#include "lib/motion/keyframe_curves.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"
#include "lib/motion/frame_limit.h"

namespace sinew {
namespace {

Eigen::Quaterniond quaternion(const double* xyzw) {
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).normalized();
}

}  // namespace

void apply_curve(const KeyframeCurve& curve, double t, JointPose& pose) {
  using Interpolation = KeyframeCurve::Interpolation;
  const std::vector<double>& T = curve.times;
  const int w = curve.width;
  const bool cubic = curve.interpolation == Interpolation::CubicSpline;
  // Element `part` of key k: with CubicSpline 0, 1, 2 = in-tangent, value, out-tangent.
  auto key = [&](std::size_t k, int part = 1) {
    return curve.values.data() + (cubic ? (3 * k + part) * w : k * w);
  };
  double out[4];
  std::copy(key(0), key(0) + w, out);
  if (t >= T.back()) {
    std::copy(key(T.size() - 1), key(T.size() - 1) + w, out);
  } else if (t > T.front()) {
    std::size_t k =
        static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
    double d = T[k + 1] - T[k], u = (t - T[k]) / d;
    if (curve.interpolation == Interpolation::Step) {
      std::copy(key(k), key(k) + w, out);
    } else if (!cubic && curve.path == KeyframeCurve::Path::Rotation) {
      Eigen::Quaterniond q = quaternion(key(k)).slerp(u, quaternion(key(k + 1)));
      out[0] = q.x(), out[1] = q.y(), out[2] = q.z(), out[3] = q.w();
    } else if (!cubic) {
      for (int i = 0; i < w; ++i) out[i] = (1 - u) * key(k)[i] + u * key(k + 1)[i];
    } else {
      double u2 = u * u, u3 = u2 * u;
      double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
             h11 = u3 - u2;
      for (int i = 0; i < w; ++i)
        out[i] = h00 * key(k)[i] + h10 * d * key(k, 2)[i] + h01 * key(k + 1)[i] +
                 h11 * d * key(k + 1, 0)[i];
      // Opposite keys can blend to nothing: keep the earlier one there.
      if (curve.path == KeyframeCurve::Path::Rotation &&
          std::hypot(std::hypot(out[0], out[1]), std::hypot(out[2], out[3])) < 1e-12) {
        std::copy(key(k), key(k) + w, out);
      }
    }
  }
  switch (curve.path) {
    case KeyframeCurve::Path::Translation:
      pose.translation = Eigen::Vector3d(out);
      break;
    case KeyframeCurve::Path::Rotation:
      pose.rotation = quaternion(out);
      break;
    case KeyframeCurve::Path::Scale:
      pose.scale = Eigen::Vector3d(out);
      break;
  }
}

void sample_curves(SkeletonClip& clip, const std::vector<KeyframeCurve>& curves) {
  if (curves.empty()) throw Error({clip.source, 0}, "the animation moves no joint");
  if (clip.frames.size() != 1)
    throw Error({clip.source, 0}, "sampling needs the clip's rest poses as its one frame");
  double start = curves.front().times.front(), end = curves.front().times.back();
  for (const KeyframeCurve& curve : curves) {
    start = std::min(start, curve.times.front());
    end = std::max(end, curve.times.back());
  }
  const double count = std::floor((end - start) / clip.frame_time + 1e-9) + 1;
  check_frame_count(count, end - start, 1 / clip.frame_time, {clip.source, 0});
  const std::vector<JointPose> rest = clip.frames.front();
  clip.frames.clear();
  for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
    double t = start + static_cast<double>(k) * clip.frame_time;
    std::vector<JointPose> poses = rest;
    for (const KeyframeCurve& curve : curves) apply_curve(curve, t, poses[curve.joint]);
    clip.frames.push_back(std::move(poses));
  }
}

}  // namespace sinew
