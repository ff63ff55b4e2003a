#pragma once
// A replay as motion other tools read: vector chains (the thesis motion format) and skeletal
// animation on the rig's skeleton (BVH).

#include <string>
#include <vector>

#include "lib/motion/skeleton_clip.h"
#include "lib/motion/vector_chain.h"
#include "lib/simulation/replay.h"

namespace sinew {

// The replay's vector chains, one frame per replay frame, frame time 1/frame rate; per chain
// (names of rig joints) as rig_poses_to_vectors builds them. Metres. `source` names where
// the chains were given, for messages.
Motion replay_vectors(const Rig& rig, const Replay& replay,
                      const std::vector<std::vector<std::string>>& chains,
                      const std::string& source = "the chains");

// The replay on the rig's skeleton, lengths times `units_per_metre` (100: centimetres, as
// BVH files usually are). The root body, at its origin, is the root joint; every rig joint a
// joint at the joint's origin, the child of the joint that moves its parent body (or of the
// root); each end effector an End Site. Each joint's frame has the world's axes at the rest
// pose and turns with the body the joint moves.
SkeletonClip replay_skeleton(const Rig& rig, const Replay& replay, double units_per_metre = 100);

}  // namespace sinew
