#include "lib/control/rig_chain.h"

#include <algorithm>

#include "lib/core/error.h"
#include "lib/motion/rig_motion.h"

namespace sinew {

RigChain rig_chain(const Rig& rig, const std::vector<std::string>& joints) {
  if (joints.empty()) throw Error("a rig chain needs at least one joint");
  RigChain chain;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint* joint = rig.find_joint(joints[i]);
    if (!joint) throw Error("rig " + rig.name + " has no joint named " + joints[i]);
    if (i > 0 && joint->parent != rig.find_joint(joints[i - 1])->child) {
      throw Error("joint " + joints[i] + " does not follow " + joints[i - 1] + " in rig " +
                  rig.name);
    }
    const int child = rig.body_index(joint->child);
    chain.points.push_back(
        {joint->name, child, rig.bodies[child].X_WB.inverse() * joint->X_WJ.translation()});
    chain.bodies.push_back(child);
  }
  if (const EndEffector* end = rig.end_effector_on(rig.bodies[chain.bodies.back()].name)) {
    chain.points.push_back({end->name, chain.bodies.back(), end->p_BE_B});
  }
  chain.root_body = chain.bodies.front();
  return chain;
}

std::vector<RigChain> rig_chains(const Rig& rig) {
  std::vector<RigChain> chains;
  for (const std::vector<std::string>& joints : end_effector_chains(rig))
    chains.push_back(rig_chain(rig, joints));
  return chains;
}

void rig_chain_points(const RigChain& chain, const std::vector<Eigen::Isometry3d>& X_WB,
                      std::vector<Eigen::Vector3d>& points_W) {
  points_W.clear();
  points_W.reserve(chain.points.size());
  for (const RigChainPoint& point : chain.points)
    points_W.push_back(X_WB[point.body] * point.p_BP_B);
  for (std::size_t k = 0; k + 1 < points_W.size(); ++k) {
    if ((points_W[k + 1] - points_W[k]).squaredNorm() == 0) {
      throw Error("the rig's chain: vector " + std::to_string(k) + " (" + chain.points[k].name +
                  " to " + chain.points[k + 1].name + ") has zero length");
    }
  }
}

VectorChain rig_vector_chain(const RigChain& chain, const std::vector<Eigen::Isometry3d>& X_WB,
                             int id) {
  std::vector<Eigen::Vector3d> points_W;
  rig_chain_points(chain, X_WB, points_W);
  std::vector<std::string> names;
  for (const RigChainPoint& point : chain.points) names.push_back(point.name);
  VectorChain vectors = make_vector_chain(id, points_W, names, "the rig's chain");
  vectors.R_WR = X_WB[chain.root_body].linear();
  return vectors;
}

std::vector<int> chain_muscles(const Rig& rig, const RigChain& chain) {
  std::vector<int> muscles;
  for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
    const Muscle& muscle = rig.muscles[m];
    if (muscle.strands.empty() || muscle.strands.front().empty()) continue;
    const int body = rig.body_index(muscle.strands.front().back().body);
    if (std::find(chain.bodies.begin(), chain.bodies.end(), body) != chain.bodies.end()) {
      muscles.push_back(static_cast<int>(m));
    }
  }
  return muscles;
}

}  // namespace sinew
