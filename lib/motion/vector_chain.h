#pragma once
// Pose vectors (thesis §5.4.3.2, appendix C): a chain of bones, root to tip, as a chain of
// vectors, and a motion as such chains frame by frame. Everything in metres and radians, in
// the world frame W of the motion. formats/vec.h reads and writes them (formats/vec.md).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// One bone of a chain: the vector from its joint to the next (appendix C's <vector>).
struct PoseVector {
  Eigen::Vector3d coords = Eigen::Vector3d::Zero();  // m, in W: next point − pos (`coords`)
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();  // rad: θ, ω, φ of eq. 5.17–5.19 (`dcosines`)
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();     // m, in W: the vector's start point (`pos`)
};

struct VectorChain {
  int id = 0;
  std::vector<PoseVector> vectors;                    // root first
  Eigen::Vector3d endnode = Eigen::Vector3d::Zero();  // m, in W: where the last vector ends
  // R_WR, the root bone's full orientation where the source knows it (a BVH or glTF joint,
  // a rig body): its columns are the root frame's x, y, z axes in W. sinew's extension of
  // the thesis format (<rootframe>); local-space comparison uses it when present.
  std::optional<Eigen::Matrix3d> R_WR;
};

struct MotionFrame {
  long long number = 1;  // the <frame=N> number
  std::vector<VectorChain> chains;
};

// Every frame holds the same chains (same ids, same number of vectors), in the same order.
struct Motion {
  std::optional<double> frame_time;  // s between frames, where known
  std::vector<MotionFrame> frames;
};

// The chain of vectors through `points_W` (m, in W, at least two): vector i runs from point i
// to point i + 1, with its angles (eq. 5.17–5.19). `what` names the chain in messages; a
// zero-length vector is a sinew::Error naming it and the two points' names in `point_names`
// (one per point, or empty).
VectorChain make_vector_chain(int id, const std::vector<Eigen::Vector3d>& points_W,
                              const std::vector<std::string>& point_names, const std::string& what);

// The chain's points: every vector's pos, then the endnode.
std::vector<Eigen::Vector3d> chain_points(const VectorChain& chain);

// The number of vectors in each chain of a frame, all chains together.
std::size_t vectors_in_frame(const MotionFrame& frame);

}  // namespace sinew
