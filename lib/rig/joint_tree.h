#pragma once
// The tree of bodies and joints that a rig's joint records describe, walked from its root
// (rig_builder.h). Appendix C's actor1/actor2 order says nothing about which body is the
// parent: the walk from the root does.

#include <array>
#include <vector>

#include "lib/geometry/bone_hull.h"
#include "lib/rig/rig_records.h"

namespace sinew {

// For each joint record, the indices into the hulls of its actor1 and actor2; a name that
// is no hull's is an Error at its actor line.
std::vector<std::array<int, 2>> joint_actors(const std::vector<BoneHull>& hulls,
                                             const std::vector<JointRecord>& joints);

struct JointTree {
  std::vector<int> bodies;  // hull indices, root first, depth first, joints taken in file order
  std::vector<int> joints;  // joint record indices, ordered as their children in `bodies`
  std::vector<int> parent;  // per joint record: the hull index of its parent body
  std::vector<int> child;   // per joint record: the hull index of its child body
};

// Walks the joints from hull `root`. A joint that closes a loop is an Error at its line; a
// body no joint reaches is an Error at its hull's line.
JointTree walk_joint_tree(const std::vector<BoneHull>& hulls,
                          const std::vector<JointRecord>& joints,
                          const std::vector<std::array<int, 2>>& actors, int root);

// The root the end effector implies: of its linkID joint's two bodies, the one farther (in
// joints) from its endlink body. Unknown names and unconnected bodies are Errors at the
// .end file's lines.
int root_from_end_effector(const std::vector<BoneHull>& hulls,
                           const std::vector<JointRecord>& joints,
                           const std::vector<std::array<int, 2>>& actors,
                           const EndEffectorRecord& end_effector);

// The hull index named `name`, or −1.
int hull_index(const std::vector<BoneHull>& hulls, const std::string& name);

}  // namespace sinew
