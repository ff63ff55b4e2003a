#pragma once
// The rig's muscles as the force models walk them every step: each strand's tendon points
// with body indices resolved once, instead of names looked up per step.

#include <vector>

#include <Eigen/Core>

#include "lib/rig/rig.h"

namespace sinew {

// A point of a tendon path: where the tendon runs over a locator (MuscleLocator::tendon_point_B,
// the hull point lifted by the locator's height), and the locator's outward surface normal.
struct TendonPoint {
  int body = 0;                 // Rig::bodies index
  bool kinematic = false;       // the body is kinematic: forces on it move nothing
  Eigen::Vector3d p_BT_B;       // m, in the body frame B
  Eigen::Vector3d normal_B;     // unit, in B
};

// One strand: its points origin first, insertion last (at least two). It carries an equal
// share of its muscle's tension (eq. 4.11).
struct TendonPath {
  int muscle = 0;         // Rig::muscles index
  int strand_count = 1;   // how many strands its muscle has
  std::vector<TendonPoint> points;
  // The k ≥ 1 whose segment from points[k − 1] to points[k] joins two bodies: the segments
  // whose pull moves the bones (one within a body pulls the body on itself).
  std::vector<int> crossings;
};

struct MusclePaths {
  int muscle_count = 0;
  std::vector<TendonPath> strands;  // every strand of every muscle, in rig order
};

// The paths of every muscle of `rig`. A locator on a body the rig lacks, a muscle without
// strands, or a strand of fewer than two locators is an Error naming the muscle.
MusclePaths muscle_paths(const Rig& rig);

}  // namespace sinew
