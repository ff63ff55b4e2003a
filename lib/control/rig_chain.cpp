#include "lib/control/rig_chain.h"

#include <algorithm>

#include "lib/core/error.h"

namespace sinew {

RigChain end_effector_chain(const Rig& rig) {
  if (!rig.end_effector) throw Error("rig " + rig.name + " has no end effector: it offers no chain to train");
  const EndEffector& end = *rig.end_effector;
  const int end_body = rig.body_index(end.body);
  if (end_body < 0) throw Error("the end effector lies on body " + end.body + ", which the rig lacks");
  // Up from the end effector's body to the linkID joint.
  std::vector<const Joint*> path;
  for (const Joint* joint = rig.joint_to(end.body);; joint = rig.joint_to(joint->parent)) {
    if (!joint) {
      throw Error("the end effector's linkID joint " + end.chain_start_joint + " is not between the root and " +
                  end.body);
    }
    path.push_back(joint);
    if (joint->name == end.chain_start_joint) break;
  }
  std::reverse(path.begin(), path.end());
  RigChain chain;
  for (const Joint* joint : path) {
    const int child = rig.body_index(joint->child);
    const Body& body = rig.bodies[child];
    chain.points.push_back({joint->name, child, body.X_WB.inverse() * joint->X_WJ.translation()});
    chain.bodies.push_back(child);
  }
  chain.points.push_back({end.name, end_body, end.p_BE_B});
  chain.root_body = chain.bodies.front();
  return chain;
}

std::vector<RigChain> rig_chains(const Rig& rig) { return {end_effector_chain(rig)}; }

VectorChain rig_vector_chain(const RigChain& chain, const std::vector<Eigen::Isometry3d>& X_WB, int id) {
  std::vector<Eigen::Vector3d> points_W;
  std::vector<std::string> names;
  points_W.reserve(chain.points.size());
  for (const RigChainPoint& point : chain.points) {
    points_W.push_back(X_WB[point.body] * point.p_BP_B);
    names.push_back(point.name);
  }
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
