#pragma once
// End Sites (as a BVH's) for the leaf bones of a skinned skeleton (glTF, FBX): a leaf joint's
// bone goes on past it, over the skin it weighs, and the chain needs its far end. See
// formats/gltf-animation.md and formats/fbx-animation.md, "End bones".

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "lib/motion/skeleton_clip.h"

namespace sinew {

// Appends to `clip` (and `rest`, its rest pose) an End Site "<name> End Site" under joint
// `joint`: from the joint towards the centroid of `bind_points` (the skin vertices whose largest
// weight is the joint's, in its bind frame), as far as they reach along that direction;
// `tip_length` sets the length, along `fallback_direction` (a unit vector in the joint's frame)
// where no vertex follows the joint. Nothing where that leaves no positive length.
void add_end_site(int joint, const std::vector<Eigen::Vector3d>& bind_points,
                  std::optional<double> tip_length, const Eigen::Vector3d& fallback_direction,
                  SkeletonClip& clip, std::vector<JointPose>& rest);

}  // namespace sinew
