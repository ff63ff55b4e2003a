#pragma once
// Finding poses in a motion fast (pose-query): every frame's vector angles are computed once
// into a flat table, and a query is one pass over it with the pose differential (eq. 5.24).

#include <cstddef>
#include <string>
#include <vector>

#include "lib/motion/pose_differential.h"
#include "lib/motion/vector_chain.h"

namespace sinew {

// The angles of every vector of every frame, in one space: frame f's vector v has its
// θ, ω, φ at angles[(f · vectors_per_frame + v) · 3 + 0..2].
struct PoseTable {
  std::size_t vectors_per_frame = 0;
  std::vector<long long> frame_numbers;
  std::vector<double> angles;

  std::size_t frames() const { return frame_numbers.size(); }
  const double* frame_angles(std::size_t index) const {
    return angles.data() + index * vectors_per_frame * 3;
  }
};

PoseTable make_pose_table(const Motion& motion, PoseSpace space);

// Whether every chain of every frame carries its root frame (R_WR).
bool has_root_frames(const Motion& motion);

// The space of a local comparison between `a` and `b`: their root frames where both carry
// them, else the root-vector basis for both.
PoseSpace local_space(const Motion& a, const Motion& b);

// The index of the frame numbered `number` in `motion`; a missing one is a sinew::Error
// naming `source` and the frames it has.
std::size_t frame_index(const Motion& motion, long long number, const std::string& source);

struct PoseMatch {
  long long frame = 0;
  double rms = 0;  // ε_primeRMS against the query (eq. 5.24)
};

// Every frame of `table` whose ε_primeRMS against `query` (vectors_per_frame angle triples,
// in the table's space) is ≤ `threshold`, best first (ties by frame number), at most `top`
// of them (0: all). The same verdict and value as rms_differential() and same_pose().
std::vector<PoseMatch> find_poses(const PoseTable& table, const double* query, double threshold,
                                  std::size_t top = 0);

}  // namespace sinew
