#pragma once
// A rig's joint and end-effector records from a skeleton's rest pose (rig-import skeleton):
// the skeleton joints that name a hull are the rig's bodies (hull-gen on a skinned file names
// each hull after its joint), each joined to the nearest of its ancestors that names one, at
// the joint's rest place. The records go to build_rig as a .jnt's and an .end's would.

#include <optional>
#include <string>
#include <vector>

#include "lib/motion/skeleton_clip.h"
#include "lib/rig/rig_records.h"

namespace sinew {

struct SkeletonJointOptions {
  JointType type = JointType::Spherical;
  // The skeleton joint's axes that become sinew's flexion (J's z) and abduction (J's y) axes:
  // 1, 2, 3 for its x, y, z, negative for the opposite direction (the thesis's: 3 and 2).
  int flexion_axis = 3;
  int abduction_axis = 2;
  // A joint or End Site of the skeleton whose rest place is the end effector, on the body of
  // its nearest joint (itself included) that names a hull; empty: none.
  std::string tip;
};

struct SkeletonRigRecords {
  std::vector<JointRecord> joints;
  std::optional<EndEffectorRecord> end_effector;
  std::vector<std::string> roots;  // the bodies no ancestor joins: the rig's root when one
};

// The records of `clip`'s rest pose (SkeletonClip::rest) for the bodies `hull_names`, in the
// clip's unit, each with the clip's file as its source. A tip the skeleton lacks, or one with
// no hull on its way to the root, is a sinew::Error; so are equal or opposite axes.
SkeletonRigRecords skeleton_rig_records(const SkeletonClip& clip,
                                        const std::vector<std::string>& hull_names,
                                        const SkeletonJointOptions& options);

}  // namespace sinew
