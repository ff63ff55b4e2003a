#include "app/import.h"

#include "formats/end.h"
#include "formats/hulls_file.h"
#include "formats/jnt.h"
#include "formats/limits_file.h"
#include "formats/mjcf_import_report.h"
#include "formats/mot.h"
#include "formats/mus.h"
#include "formats/rig_file.h"
#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_model_check.h"
#include "lib/physics/tendon_length_check.h"

namespace sinew {
namespace {

// Defaults, then the limits file, then the options' own settings: the last setting wins.
std::vector<JointSetting> joint_settings(const std::string& limits,
                                         const std::vector<JointSetting>& given) {
  std::vector<JointSetting> settings;
  if (!limits.empty()) settings = read_limits_file(limits);
  settings.insert(settings.end(), given.begin(), given.end());
  return settings;
}

// The report's tables of tendon lengths over `path`, the root's joints held and then moved.
std::string tendon_length_tables(const std::string& model_path, const std::string& path,
                                 const MjcfModel& model, const Rig& rig,
                                 const MjcfRigReport& report) {
  const CoordinateTable clip = read_mot_file(path).table;
  if (clip.in_degrees)
    throw Error({path, 0},
                "the tendon check needs the angles in radians (inDegrees=no), as MuJoCo's qpos");
  std::string text;
  for (bool hold : {true, false}) {
    text += format_tendon_length_errors(
        "tendon lengths over " + path + " (" + std::to_string(clip.rows.size()) +
            " frames), rig against MuJoCo, " +
            (hold
                 ? "the root's joints held at rest (the wrapping approximation alone)"
                 : "the root's joints moved by the table in MuJoCo (the rig's root cannot follow)"),
        compare_tendon_lengths(model_path, model, rig, report, clip.columns, clip.rows, hold));
  }
  return text;
}

}  // namespace

std::vector<OutputFile> import_thesis_rig(const ThesisImportRequest& request) {
  if (request.options.root.empty() && request.end.empty()) {
    throw Error({request.joints, 0},
                "cannot tell the root body: give --root NAME, or an end-effector file (--end)");
  }
  RigBuildOptions options = request.options;
  options.joint_settings = joint_settings(request.limits, request.options.joint_settings);
  const std::vector<BoneHull> hulls = read_hulls_file(request.hulls);
  const std::vector<JointRecord> joints = read_jnt_file(request.joints);
  const std::vector<MuscleGroupRecord> muscles = read_mus_file(request.muscles);
  std::optional<EndEffectorRecord> end;
  if (!request.end.empty()) end = read_end_file(request.end);
  const Rig rig = build_rig(hulls, joints, muscles, end, options);
  std::vector<OutputFile> files{{request.output, format_rig(rig)}};
  if (!request.mjcf_out.empty()) {
    MjcfOptions mjcf;
    mjcf.joint_wraps = request.mjcf_joint_wraps;
    files.push_back({request.mjcf_out, rig_to_mjcf(rig, mjcf)});
    inspect_mjcf(files.back().contents);  // MuJoCo must accept it before anything is written
  }
  return files;
}

std::vector<OutputFile> import_mjcf_rig(const MjcfImportRequest& request) {
  MjcfRigOptions options = request.options;
  options.joint_settings = joint_settings(request.limits, request.options.joint_settings);
  MjcfLoadOptions load;
  load.wrap_reference = request.wrap_reference;
  const MjcfModel model = load_mjcf_model(request.model, load);
  MjcfRigReport report;
  const Rig rig = rig_from_mjcf(model, options, &report);
  inspect_mjcf(rig_to_mjcf(rig));  // the rig must make a model MuJoCo accepts
  std::vector<OutputFile> files{{request.output, format_rig(rig)}};
  if (!request.report.empty()) {
    std::string text = format_mjcf_import_report(model, rig, report);
    if (!request.tendon_check.empty())
      text += tendon_length_tables(request.model, request.tendon_check, model, rig, report);
    files.push_back({request.report, text});
  }
  return files;
}

}  // namespace sinew
