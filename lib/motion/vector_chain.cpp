#include "lib/motion/vector_chain.h"

#include "lib/core/error.h"
#include "lib/motion/pose_differential.h"

namespace sinew {

VectorChain make_vector_chain(int id, const std::vector<Eigen::Vector3d>& points_W,
                              const std::vector<std::string>& point_names,
                              const std::string& what) {
  if (points_W.size() < 2) throw Error(what + ": a chain needs at least two points");
  VectorChain chain;
  chain.id = id;
  for (std::size_t i = 0; i + 1 < points_W.size(); ++i) {
    PoseVector vector;
    vector.pos = points_W[i];
    vector.coords = points_W[i + 1] - points_W[i];
    if (vector.coords.squaredNorm() == 0) {
      std::string between = point_names.size() == points_W.size()
                                ? " (" + point_names[i] + " to " + point_names[i + 1] + ")"
                                : "";
      throw Error(what + ": vector " + std::to_string(i) + between + " has zero length");
    }
    vector.angles = direction_angles(vector.coords);
    chain.vectors.push_back(vector);
  }
  chain.endnode = points_W.back();
  return chain;
}

std::vector<Eigen::Vector3d> chain_points(const VectorChain& chain) {
  std::vector<Eigen::Vector3d> points;
  for (const PoseVector& vector : chain.vectors) points.push_back(vector.pos);
  points.push_back(chain.endnode);
  return points;
}

std::size_t vectors_in_frame(const MotionFrame& frame) {
  std::size_t count = 0;
  for (const VectorChain& chain : frame.chains) count += chain.vectors.size();
  return count;
}

}  // namespace sinew
