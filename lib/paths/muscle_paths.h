#pragma once
// The rig's muscles as the force models walk them every step: each strand's tendon points
// with body indices resolved once, instead of names looked up per step, and the cylinders
// its segments wrap around at the joints they cross (joint_wrap.h).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "lib/paths/joint_wrap.h"
#include "lib/rig/rig.h"

namespace sinew {

// A point of a tendon path: where the tendon runs over a locator (MuscleLocator::tendon_point_B,
// the hull point lifted by the locator's height), and the locator's outward surface normal.
struct TendonPoint {
  int body = 0;              // Rig::bodies index
  bool kinematic = false;    // the body is kinematic: forces on it move nothing
  Eigen::Vector3d p_BT_B;    // m, in the body frame B
  Eigen::Vector3d normal_B;  // unit, in B
};

// A segment of a path that joins two bodies: the segments whose pull moves the bones (one
// within a body pulls the body on itself).
struct TendonCrossing {
  int k = 1;  // the segment from points[k − 1] to points[k]
  // Where the two bodies are a joint's parent and child and the segment passes over the
  // joint at the rest pose: the cylinder it wraps around there (joint_wrap.h).
  std::optional<JointWrap> wrap;
  bool parent_first = true;  // points[k − 1] lies on the joint's parent (else points[k] does)
};

// One strand: its points origin first, insertion last (at least two). It carries an equal
// share of its muscle's tension (eq. 4.11).
struct TendonPath {
  int muscle = 0;        // Rig::muscles index
  int strand_count = 1;  // how many strands its muscle has
  std::vector<TendonPoint> points;
  std::vector<TendonCrossing> crossings;
};

struct MusclePaths {
  int muscle_count = 0;
  std::vector<TendonPath> strands;  // every strand of every muscle, in rig order
};

// The paths of every muscle of `rig`. A locator on a body the rig lacks, a muscle without
// strands, or a strand of fewer than two locators is an Error naming the muscle.
MusclePaths muscle_paths(const Rig& rig);

// The cylinder a tendon segment between the tendon points p_parent_B (on body `parent`) and
// p_child_B (on body `child`, each in its body's frame) wraps around, when `joint` joins the
// two: about the joint's rotation axis, fixed in one of the bodies (the first axis, in the
// parent, when no translation comes before it; the last, in the child), about which the
// segment has the larger moment arm at the rest pose; the radius is the segment's distance
// from that axis there (signed_axis_distance: its moment arm, measured in the plane normal
// to the axis), the side its sign. Nullopt when the joint has no such axis, or the segment has
// (almost) no moment arm about it, or the point of the segment nearest the axis is not between its
// ends (it does not pass over the joint).
std::optional<JointWrap> joint_wrap(const Rig& rig, const Joint& joint, int parent,
                                    const Eigen::Vector3d& p_parent_B, int child,
                                    const Eigen::Vector3d& p_child_B);

}  // namespace sinew
