#include "lib/physics/tendon_length_check.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "lib/core/error.h"
#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_import.h"
#include "lib/physics/mujoco_model_check.h"

namespace sinew {

std::vector<TendonLengthError> compare_tendon_lengths(const std::string& mjcf_path,
                                                      const MjcfModel& model, const Rig& rig,
                                                      const MjcfRigReport& report,
                                                      const std::vector<std::string>& columns,
                                                      const std::vector<std::vector<double>>& rows,
                                                      bool hold_root_joints) {
  if (rows.empty()) throw Error("no poses to compare tendon lengths at");
  // The model's side: the columns naming its hinges and slides.
  std::vector<std::string> joints;
  std::vector<std::size_t> used;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    for (const MjcfJoint& joint : model.joints) {
      const bool root_joint = std::find(report.root_joints.begin(), report.root_joints.end(),
                                        joint.name) != report.root_joints.end();
      if (joint.name == columns[c] && joint.kind != MjcfJoint::Kind::Ball &&
          joint.kind != MjcfJoint::Kind::Free && !(hold_root_joints && root_joint)) {
        joints.push_back(joint.name);
        used.push_back(c);
      }
    }
  }
  std::vector<std::vector<double>> model_rows;
  std::vector<std::map<std::string, double>> rig_poses;
  for (const std::vector<double>& row : rows) {
    std::vector<double> values;
    std::map<std::string, double> by_joint;
    for (std::size_t k = 0; k < used.size(); ++k) {
      values.push_back(row[used[k]]);
      by_joint[joints[k]] = row[used[k]];
    }
    model_rows.push_back(values);
    std::map<std::string, double> pose;
    for (const MjcfRigReport::Coordinate& coordinate : report.coordinates) {
      auto value = by_joint.find(coordinate.mjcf_joint);
      if (value != by_joint.end())
        pose[mjcf_joint_name(coordinate.joint, coordinate.axis)] = value->second;
    }
    rig_poses.push_back(pose);
  }
  const TendonLengths mujoco = mjcf_tendon_lengths(mjcf_path, joints, model_rows);
  const std::vector<MjcfSummary> imported = inspect_mjcf_poses(rig_to_mjcf(rig), rig_poses);

  std::vector<TendonLengthError> errors;
  for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
    TendonLengthError error;
    error.muscle = rig.muscles[m].name;
    error.tendon = report.muscle_tendons.at(m);
    const auto t = std::find(mujoco.tendons.begin(), mujoco.tendons.end(), error.tendon) -
                   mujoco.tendons.begin();
    if (t == static_cast<long>(mujoco.tendons.size()))
      throw Error("the model has no tendon '" + error.tendon + "'");
    double squares = 0, relative_squares = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double reference = mujoco.lengths[k][t];
      const double difference =
          std::abs(imported[k].tendon_lengths.at(mjcf_tendon_name(rig.muscles[m], 0)) - reference);
      error.mean_length += reference / static_cast<double>(rows.size());
      error.max_error = std::max(error.max_error, difference);
      error.max_relative = std::max(error.max_relative, difference / reference);
      squares += difference * difference;
      relative_squares += difference * difference / (reference * reference);
    }
    error.rms_error = std::sqrt(squares / static_cast<double>(rows.size()));
    error.rms_relative = std::sqrt(relative_squares / static_cast<double>(rows.size()));
    errors.push_back(error);
  }
  return errors;
}

}  // namespace sinew
