#pragma once
// mocap-to-vectors as a library call: skeletal motion in, vector chains (thesis §5.4.3.2,
// appendix C) out, with frame selection, resampling, unit conversion and mirroring.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lib/motion/skeleton_clip.h"
#include "lib/motion/vector_chain.h"

namespace sinew {

struct MocapOptions {
  // One list of joint names per chain, root first. The chain's vectors run from each joint
  // to the next; where the last joint has an End Site, one more vector runs to it.
  std::vector<std::vector<std::string>> chains;
  // Chain names to the clip's joint names, for capture from another skeleton; a name not
  // in the map is looked up as it is.
  std::map<std::string, std::string> joint_map;
  // Input frames to keep, 1-based and inclusive, before resampling; all when unset.
  std::optional<long long> first_frame, last_frame;
  std::optional<double> frame_rate;  // resample to this many frames per second (slerp)
  std::optional<int> mirror_axis;    // 0, 1, 2: reflect x, y or z (capture of the other hand)
  // The clip's length unit, as how many make a metre (100 for cm): dividing by that whole
  // number reads 1.23 cm as 0.0123 m, where multiplying by 0.01 gives 0.012300000000000002.
  double units_per_metre = 100;
};

// The vector chains of every kept frame of `clip`, in metres, frames numbered from 1. Each
// chain carries its root joint's turn from the clip's rest pose (R_WR, formats/vec.md) as its
// root frame. A chain naming an
// unknown joint is a sinew::Error that lists the clip's joints; so are a frame range outside
// the clip and a zero-length vector (naming the frame and the two joints). A joint at the
// previous joint's point in every frame (a zero offset) is merged into the next bone, with a
// warning ("file: warning: ...") added to `warnings` where given.
Motion mocap_to_vectors(const SkeletonClip& clip, const MocapOptions& options,
                        std::vector<std::string>* warnings = nullptr);

// Chain `id` of frame `number` through `points_W` (m, in W; named by `names`), with root frame
// R_WR; a zero-length vector is a sinew::Error naming `source`, the frame and the two points.
VectorChain frame_chain(int id, long long number, const std::vector<Eigen::Vector3d>& points_W,
                        const std::vector<std::string>& names, const Eigen::Matrix3d& R_WR,
                        const std::string& source);

// What mocap-to-vectors does to motion that is already vector chains (a .vec file): keeps
// the frames of the range, renumbered from 1, and mirrors. Chains, a joint map and
// resampling need skeletal motion and are a sinew::Error here.
Motion rework_vectors(const Motion& motion, const MocapOptions& options, const std::string& source);

// The frames first..last (1-based, inclusive; unset: the ends) of `count`, as 0-based
// [begin, end); outside 1..count is a sinew::Error naming `source`.
std::pair<std::size_t, std::size_t> frame_range(std::size_t count, std::optional<long long> first,
                                                std::optional<long long> last,
                                                const std::string& source);

// The motion reflected in the plane through the origin normal to `axis` (0 = x): points and
// vectors have that coordinate negated, angles are recomputed, and a root frame R becomes
// S·R·S (S the reflection): the mirror image of the root bone's frame, kept right-handed by
// negating its axis `axis`.
void mirror_motion(Motion& motion, int axis);

}  // namespace sinew
