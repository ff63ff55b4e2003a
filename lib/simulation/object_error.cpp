#include "lib/simulation/object_error.h"

#include <cmath>

#include "lib/core/error.h"

namespace sinew {

std::vector<Eigen::Isometry3d> captured_object_poses(
    const RigObject& object, const std::vector<std::array<double, 7>>& rows) {
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::array<double, 7>& v = rows[r];
    for (double value : v) {
      if (!std::isfinite(value))
        throw Error("object motion row " + std::to_string(r + 1) + ": a value is not finite");
    }
    Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1) > 1e-3)
      throw Error("object motion row " + std::to_string(r + 1) + ": the quaternion's norm is " +
                  std::to_string(q.norm()) + ", not 1");
    Eigen::Isometry3d X_OF = Eigen::Isometry3d::Identity();
    X_OF.linear() = q.normalized().toRotationMatrix();
    X_OF.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    poses.push_back(object.X_WO * X_OF);
  }
  return poses;
}

ObjectError object_error(const std::vector<Eigen::Isometry3d>& captured,
                         const std::vector<Eigen::Isometry3d>& replayed,
                         std::optional<int> push_frame, const Eigen::Vector3d& up) {
  if (captured.size() != replayed.size() || captured.empty())
    throw Error("the object's replay has " + std::to_string(replayed.size()) +
                " frames, its captured motion " + std::to_string(captured.size()));
  ObjectError error;
  error.frames = static_cast<int>(captured.size());
  double position = 0, orientation = 0, after = 0;
  int within = 0, after_frames = 0;
  for (std::size_t f = 0; f < captured.size(); ++f) {
    const double distance = (replayed[f].translation() - captured[f].translation()).norm();
    const double angle =
        Eigen::AngleAxisd(replayed[f].linear() * captured[f].linear().transpose()).angle();
    position += distance * distance;
    orientation += angle * angle;
    error.position_max_mm = std::max(error.position_max_mm, distance * 1e3);
    error.orientation_max_degrees = std::max(error.orientation_max_degrees, angle * 180 / M_PI);
    within += distance <= kObjectHeldDistance;
    if (distance > kObjectDropDistance && error.dropped_frame == 0)
      error.dropped_frame = static_cast<int>(f) + 1;
    if (push_frame && static_cast<int>(f) >= *push_frame) {
      after += distance * distance;
      ++after_frames;
    }
  }
  const double start_c = up.dot(captured.front().translation());
  const double start_r = up.dot(replayed.front().translation());
  for (std::size_t f = 0; f < captured.size(); ++f) {
    if (up.dot(captured[f].translation()) - start_c < kObjectLiftHeight) continue;
    error.lifted = error.lifted.value_or(false) ||
                   up.dot(replayed[f].translation()) - start_r >= kObjectLiftHeight;
  }
  for (std::size_t f = 0; f < captured.size() && error.lifted.has_value(); ++f) {
    if (up.dot(captured[f].translation()) - start_c < kObjectRiseHeight) continue;
    const std::size_t before = f > 0 ? f - 1 : 0;
    error.before_lift_mm =
        (replayed[before].translation() - captured[before].translation()).norm() * 1e3;
    break;
  }
  const double n = static_cast<double>(captured.size());
  error.position_rms_mm = std::sqrt(position / n) * 1e3;
  error.orientation_rms_degrees = std::sqrt(orientation / n) * 180 / M_PI;
  error.within_fraction = within / n;
  error.held = error.dropped_frame == 0 && error.within_fraction >= kObjectHeldFraction;
  if (after_frames > 0) error.position_rms_after_push_mm = std::sqrt(after / after_frames) * 1e3;
  return error;
}

}  // namespace sinew
