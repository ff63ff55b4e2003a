#include "lib/motion/pose_search.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"

namespace sinew {

PoseTable make_pose_table(const Motion& motion, PoseSpace space) {
  PoseTable table;
  if (motion.frames.empty()) return table;
  table.vectors_per_frame = vectors_in_frame(motion.frames.front());
  table.frame_numbers.reserve(motion.frames.size());
  table.angles.reserve(motion.frames.size() * table.vectors_per_frame * 3);
  std::vector<Eigen::Vector3d> angles;
  for (const MotionFrame& frame : motion.frames) {
    angles.clear();
    append_frame_angles(frame, space, angles);
    if (angles.size() != table.vectors_per_frame) {
      throw Error("frame " + std::to_string(frame.number) + " has " +
                  std::to_string(angles.size()) + " vectors, the first frame " +
                  std::to_string(table.vectors_per_frame));
    }
    table.frame_numbers.push_back(frame.number);
    for (const Eigen::Vector3d& a : angles)
      table.angles.insert(table.angles.end(), a.data(), a.data() + 3);
  }
  return table;
}

bool has_root_frames(const Motion& motion) {
  for (const MotionFrame& frame : motion.frames) {
    for (const VectorChain& chain : frame.chains) {
      if (!chain.R_WR) return false;
    }
  }
  return true;
}

PoseSpace local_space(const Motion& a, const Motion& b) {
  return has_root_frames(a) && has_root_frames(b) ? PoseSpace::LocalRootFrame
                                                  : PoseSpace::LocalRootVector;
}

std::size_t frame_index(const Motion& motion, long long number, const std::string& source) {
  auto found =
      std::lower_bound(motion.frames.begin(), motion.frames.end(), number,
                       [](const MotionFrame& frame, long long n) { return frame.number < n; });
  if (found == motion.frames.end() || found->number != number) {
    std::string range = motion.frames.empty()
                            ? "no frames"
                            : "frames " + std::to_string(motion.frames.front().number) + " to " +
                                  std::to_string(motion.frames.back().number);
    throw Error({source, 0},
                "no frame " + std::to_string(number) + " (the file has " + range + ")");
  }
  return static_cast<std::size_t>(found - motion.frames.begin());
}

std::vector<PoseMatch> find_poses(const PoseTable& table, const double* query, double threshold,
                                  std::size_t top) {
  const std::size_t n = table.vectors_per_frame;
  std::vector<PoseMatch> matches;
  if (n == 0) return matches;
  // A cheap bound first (Σ ε_prime² ≤ n·δ², with room for rounding), then the exact test of
  // same_pose() on the RMS computed as rms_differential() computes it.
  const double bound = static_cast<double>(n) * threshold * threshold * (1 + 1e-9);
  const double* row = table.angles.data();
  for (std::size_t f = 0; f < table.frames(); ++f, row += 3 * n) {
    double sum = 0;
    for (std::size_t v = 0; v < n; ++v) sum += epsilon_prime_squared(query + 3 * v, row + 3 * v);
    if (sum > bound) continue;
    double rms = std::sqrt(sum / static_cast<double>(n));
    if (same_pose(rms, threshold)) matches.push_back({table.frame_numbers[f], rms});
  }
  auto better = [](const PoseMatch& a, const PoseMatch& b) {
    return a.rms != b.rms ? a.rms < b.rms : a.frame < b.frame;
  };
  if (top > 0 && top < matches.size()) {
    std::partial_sort(matches.begin(), matches.begin() + static_cast<std::ptrdiff_t>(top),
                      matches.end(), better);
    matches.resize(top);
  } else {
    std::sort(matches.begin(), matches.end(), better);
  }
  return matches;
}

}  // namespace sinew
