#pragma once
// How closely a grasp's object followed its captured path (simulate --object-motion): MyoDM's
// measures (MyoSuite's myodm_v0.py): the episode ends once the object is 25 cm from its
// reference; sinew calls it held where that never happens and the object stays within 2 cm on
// at least 80% of the frames.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "lib/rig/rig.h"

namespace sinew {

constexpr double kObjectDropDistance = 0.25;  // m: MyoDM's obj_fail_thresh
constexpr double kObjectHeldDistance = 0.02;  // m
constexpr double kObjectHeldFraction = 0.8;   // of the frames
constexpr double kObjectLiftHeight = 0.02;    // m: MyoDM's lift_bonus_thresh
constexpr double kObjectRiseHeight = 0.005;   // m: where a captured lift starts

struct ObjectError {
  int frames = 0;
  double position_rms_mm = 0, position_max_mm = 0;  // of O's origin
  double orientation_rms_degrees = 0, orientation_max_degrees = 0;
  double within_fraction = 0;  // of the frames, within kObjectHeldDistance
  int dropped_frame = 0;       // the first frame (from 1) beyond kObjectDropDistance; 0: none
  bool held = false;
  // Over the frames from the first push on (where the replay was pushed).
  std::optional<double> position_rms_after_push_mm;
  // Where the captured object rises kObjectLiftHeight above its start (MyoDM's lift bonus):
  // whether the replayed one did too, on a frame the captured one was up; nullopt where the
  // capture lifts nothing (an object held by lying still is held, and lifted nowhere).
  std::optional<bool> lifted;
  // Where the capture lifts it: the object's distance from its captured pose on the last frame
  // before the capture raises it kObjectRiseHeight (mm), what the hand's approach did to it
  // before any lift (issue 27: MyoDM's deep captured fingers push most objects 1-2 cm away).
  std::optional<double> before_lift_mm;
};

// The object's captured poses: per row of (x, y, z, qw, qx, qy, qz), O's pose relative to where
// the model places it (X_WO · [R(q), (x, y, z)]: MyoDM's object joints, three slides and three
// hinges in O). A quaternion of norm far from 1 (by more than 1e-3) or a value not finite is an
// Error naming the row (from 1).
std::vector<Eigen::Isometry3d> captured_object_poses(
    const RigObject& object, const std::vector<std::array<double, 7>>& rows);

// `replayed` against `captured`, frame by frame (the same count, or an Error); `push_frame`: the
// first frame (from 0) of a push, where there is one; `up`: the unit vector against gravity.
ObjectError object_error(const std::vector<Eigen::Isometry3d>& captured,
                         const std::vector<Eigen::Isometry3d>& replayed,
                         std::optional<int> push_frame = std::nullopt,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

}  // namespace sinew
