#include "app/import.h"

#include <algorithm>

#include "formats/end.h"
#include "formats/hulls_file.h"
#include "formats/jnt.h"
#include "formats/limits_file.h"
#include "formats/mjcf_import_report.h"
#include "formats/mjcf_numbers.h"
#include "formats/mot.h"
#include "formats/motion_input.h"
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

// The MJCF muscles of `rig` whose model gives no length range get MuJoCo's own (its compiler's
// default, which the import turns off: lib/physics/mujoco_import.h), so that they pull in the
// native model as in the model.
void fill_length_ranges(const std::string& model, Rig& rig) {
  std::vector<std::string> missing;
  for (const Muscle& muscle : rig.muscles) {
    if (muscle.model && !(muscle.model->length_range[0] < muscle.model->length_range[1]))
      missing.push_back(muscle.name);
  }
  if (missing.empty()) return;
  const std::vector<std::array<double, 2>> ranges = mjcf_length_ranges(model, missing);
  for (std::size_t k = 0; k < missing.size(); ++k) {
    Muscle& muscle = *std::find_if(rig.muscles.begin(), rig.muscles.end(),
                                   [&](const Muscle& m) { return m.name == missing[k]; });
    muscle.model->length_range = ranges[k];
  }
}

// The rig file, and the rig as MuJoCo XML where asked for (MuJoCo must accept it before
// anything is written).
std::vector<OutputFile> rig_files(const Rig& rig, const std::string& output,
                                  const std::string& mjcf_out, bool mjcf_joint_wraps) {
  std::vector<OutputFile> files{{output, format_rig(rig)}};
  if (!mjcf_out.empty()) {
    MjcfOptions mjcf;
    mjcf.joint_wraps = mjcf_joint_wraps;
    files.push_back({mjcf_out, rig_to_mjcf(rig, mjcf)});
    inspect_mjcf(files.back().contents);
  }
  return files;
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
  return rig_files(rig, request.output, request.mjcf_out, request.mjcf_joint_wraps);
}

std::vector<OutputFile> import_skeleton_rig(const SkeletonImportRequest& request,
                                            std::vector<std::string>* warnings) {
  const MotionFormat format = motion_format(request.skeleton);
  if (format == MotionFormat::Vectors || format == MotionFormat::Mot)
    throw Error({request.skeleton, 0}, "not a skeleton file (BVH, glTF or FBX)");
  const SkeletonClip clip = read_skeleton_clip(request.skeleton, ClipRequest{}, format);
  if (warnings) {
    for (const std::string& warning : clip.warnings) {
      if (warning.find(kRestPoseOnly) == std::string::npos)  // a rest pose is all it reads
        warnings->push_back(warning);
    }
  }
  const std::vector<BoneHull> hulls = read_hulls_file(request.hulls);
  std::vector<std::string> names;
  for (const BoneHull& hull : hulls) names.push_back(hull.name);
  const SkeletonRigRecords records = skeleton_rig_records(clip, names, request.joints);
  RigBuildOptions options = request.options;
  options.joint_settings = joint_settings(request.limits, request.options.joint_settings);
  // The unit given, else the file's own (FBX), else its format's.
  options.metres_per_unit = request.unit.empty() && clip.units_per_metre
                                ? 1 / *clip.units_per_metre
                                : metres_per_unit_or_default(request.unit, format);
  if (options.root.empty() && !records.end_effector) {
    if (records.roots.size() != 1) {
      std::string roots;
      for (const std::string& root : records.roots) roots += (roots.empty() ? "" : ", ") + root;
      throw Error({request.skeleton, 0},
                  "cannot tell the root body among the joints that name a "
                  "hull and have none above them (" +
                      roots + "): give --root NAME or --tip JOINT");
    }
    options.root = records.roots.front();
  }
  const std::vector<MuscleGroupRecord> muscles =
      request.muscles.empty() ? std::vector<MuscleGroupRecord>{} : read_mus_file(request.muscles);
  Rig rig = build_rig(hulls, records.joints, muscles, records.end_effector, options);
  for (EndEffector& end : rig.end_effectors) {
    end.point = EndEffector::Point::SkeletonJoint;
    end.site = request.joints.tip;
  }
  return rig_files(rig, request.output, request.mjcf_out, request.mjcf_joint_wraps);
}

std::vector<OutputFile> import_mjcf_rig(const MjcfImportRequest& request) {
  MjcfRigOptions options = request.options;
  options.joint_settings = joint_settings(request.limits, request.options.joint_settings);
  MjcfLoadOptions load;
  load.wrap_reference = request.wrap_reference;
  check_mjcf_numbers(request.model);
  const MjcfModel model = load_mjcf_model(request.model, load);
  MjcfRigReport report;
  Rig rig = rig_from_mjcf(model, options, &report);
  fill_length_ranges(request.model, rig);
  MjcfOptions export_options;
  export_options.physics = request.mjcf_physics;
  export_options.model_muscles = has_model_muscles(rig);
  const std::string mjcf = rig_to_mjcf(rig, export_options);
  inspect_mjcf(mjcf);  // the rig must make a model MuJoCo accepts
  std::vector<OutputFile> files{{request.output, format_rig(rig)}};
  if (!request.mjcf_out.empty()) files.push_back({request.mjcf_out, mjcf});
  if (!request.report.empty()) {
    std::string text = format_mjcf_import_report(model, rig, report);
    if (!request.tendon_check.empty())
      text += tendon_length_tables(request.model, request.tendon_check, model, rig, report);
    files.push_back({request.report, text});
  }
  return files;
}

}  // namespace sinew
