#pragma once
// A rig's finger as a chain of pose vectors (§5.4.3.2), so that its simulated pose compares
// with a captured vector chain: the points are the origins of the joints from the end
// effector's linkID joint down to the end effector's body, then the end effector itself.
// For the sample forefinger: WristJnt, MCPJnt, PIPJnt, DIPJnt, the fingertip; four vectors,
// the metacarpal first, as mocap-to-vectors makes from the BVH's WristJnt…End Site.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/motion/vector_chain.h"
#include "lib/rig/rig.h"

namespace sinew {

struct RigChainPoint {
  std::string name;        // the joint's, or the end effector's
  int body = 0;            // Rig::bodies index of the body it moves with
  Eigen::Vector3d p_BP_B;  // m, in that body's frame B
};

struct RigChain {
  std::vector<RigChainPoint> points;  // root first, the end effector last
  int root_body = 0;        // the body of the first vector (its frame is the chain's R_WR)
  std::vector<int> bodies;  // every body the chain's vectors lie on, root first
};

// The chain through the rig joints named `joints` (root first, each the child of the one
// before), ending at an end effector when the last joint's child carries one. Unknown joints,
// or joints that do not follow each other, are an Error.
RigChain rig_chain(const Rig& rig, const std::vector<std::string>& joints);

// The chains a rig offers to be matched, in order, with a captured motion's chains: one per
// end effector, in Rig::end_effectors order (end_effector_chains of lib/motion/rig_motion.h:
// a finger each).
std::vector<RigChain> rig_chains(const Rig& rig);

// The points of `chain` (root first) with the bodies at X_WB (Rig::bodies order, m, in W), into
// `points_W`; two in one place, a vector of zero length, are an Error naming them.
void rig_chain_points(const RigChain& chain, const std::vector<Eigen::Isometry3d>& X_WB,
                      std::vector<Eigen::Vector3d>& points_W);

// The vector chain of `chain` with the bodies at X_WB (Rig::bodies order, m, in W); R_WR is
// the root body's orientation.
VectorChain rig_vector_chain(const RigChain& chain, const std::vector<Eigen::Isometry3d>& X_WB,
                             int id);

// The muscles (Rig::muscles indices, in order) that move `chain`: those whose insertion
// (the last locator of the first strand) lies on one of its bodies.
std::vector<int> chain_muscles(const Rig& rig, const RigChain& chain);

}  // namespace sinew
