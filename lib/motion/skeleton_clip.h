#pragma once
// Skeletal animation as motion capture and key-framing give it (BVH, glTF, FBX): a tree of
// joints, and per frame each joint's pose relative to its parent. Readers in formats/ build
// it; forward kinematics turns a frame into world transforms; mocap_to_vectors.h turns it
// into vector chains. Lengths are in the clip's own unit (BVH: usually cm; glTF: m).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/core/frame_rate.h"

namespace sinew {

struct SkeletonJoint {
  std::string name;
  int parent = -1;        // index into SkeletonClip::joints, −1 for a root
  bool end_site = false;  // a BVH End Site: a point at the end of a branch, never animated
};

// A joint's pose in its parent's frame P (for a root: in the world W): X_PJ = T·R·S.
struct JointPose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // clip unit, in P
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

struct SkeletonClip {
  std::string source;  // the file it came from, for messages
  // The length unit the file declares, as how many make a metre (FBX's UnitScaleFactor);
  // unset where the format has none of its own.
  std::optional<double> units_per_metre;
  std::vector<SkeletonJoint> joints;           // every parent before its children
  double frame_time = 1 / kDefaultFrameRate;   // s
  std::vector<std::vector<JointPose>> frames;  // frames[f][j]: joint j at frame f
  // Each joint's pose at the skeleton's rest pose, which root frames are measured from
  // (formats/vec.md): a BVH's HIERARCHY (every channel 0), a glTF's or FBX's node transforms
  // without the animation. Empty: every joint at its frame-0 translation, unturned.
  std::vector<JointPose> rest;
  // What the reading let pass ("file:line: warning: ..."): a BVH whose Frames: disagrees with
  // its frame lines, say.
  std::vector<std::string> warnings;

  int find_joint(const std::string& name) const;  // −1 when absent
  // The names of the joints that are not End Sites, in file order, comma-separated.
  std::string joint_names() const;
};

// The warning of a glTF or FBX file with a skeleton and no animation, read as its rest pose.
inline constexpr const char* kRestPoseOnly =
    "warning: no animations: the skeleton's rest pose (its node transforms) is read as the one "
    "frame";

// Forward kinematics: X_WJ of every joint at frame `frame` (0-based), in the clip's unit.
std::vector<Eigen::Affine3d> world_transforms(const SkeletonClip& clip, std::size_t frame);
// The same of the joints at `poses` (one per joint: a frame, or the rest pose).
std::vector<Eigen::Affine3d> world_transforms(const SkeletonClip& clip,
                                              const std::vector<JointPose>& poses);

// R_WJ(rest) of every joint: its world orientation at the rest pose (SkeletonClip::rest).
std::vector<Eigen::Matrix3d> rest_orientations(const SkeletonClip& clip);

// Linear interpolation of translation and scale, slerp of the rotation; `t` in [0, 1].
JointPose interpolate(const JointPose& a, const JointPose& b, double t);

// The clip resampled to one frame every `frame_time` seconds, from its first frame to its
// last (the last output frame at or before the clip's end), interpolating neighbouring
// frames with interpolate().
SkeletonClip resample(const SkeletonClip& clip, double frame_time);

}  // namespace sinew
