#include "app/convert.h"

#include <cmath>
#include <cstdio>

#include "formats/mot.h"
#include "formats/rig_file.h"
#include "formats/vec.h"
#include "lib/control/inverse_kinematics.h"
#include "lib/control/rig_chain.h"
#include "lib/core/error.h"
#include "lib/core/frame_rate.h"

namespace sinew {
namespace {

constexpr double kDegreesPerRadian = 180 / 3.14159265358979323846;

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// Per frame of the fit: its residual, as a table (time, then the three figures).
CoordinateTable residual_table(const std::vector<IkFrame>& frames, double frame_time,
                               const std::string& source) {
  CoordinateTable table;
  table.source = source;
  table.in_degrees = true;
  table.columns = {"direction_rms_deg", "direction_max_deg", "points_rms_mm"};
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const FitResidual& r = frames[k].residual;
    table.times.push_back(static_cast<double>(k) * frame_time);
    table.rows.push_back(
        {r.rms_rad * kDegreesPerRadian, r.max_rad * kDegreesPerRadian, r.points_rms_m * 1000});
  }
  return table;
}

// A warning where the fit misses anywhere by more than kFitWarningDegrees.
void warn_of_residual(const std::vector<IkFrame>& frames, const Motion& capture,
                      const std::string& rig, const std::string& source,
                      std::vector<std::string>& warnings) {
  std::size_t worst = 0;
  double squares = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].residual.max_rad > frames[worst].residual.max_rad) worst = k;
    squares += frames[k].residual.rms_rad * frames[k].residual.rms_rad;
  }
  if (frames.empty() || frames[worst].residual.max_rad * kDegreesPerRadian <= kFitWarningDegrees)
    return;
  const double rms = std::sqrt(squares / static_cast<double>(frames.size()));
  warnings.push_back(
      Error({source, 0},
            "warning: the fit onto rig '" + rig + "' misses a bone's direction by up to " +
                fixed(frames[worst].residual.max_rad * kDegreesPerRadian, 3) + "° (frame " +
                std::to_string(capture.frames[worst].number) + "; " +
                fixed(rms * kDegreesPerRadian, 3) + "° RMS over the frames) and the points by " +
                fixed(frames[worst].residual.points_rms_m * 1000, 3) +
                " mm RMS there, from the chains' roots: a capture of another skeleton, or chains "
                "that name other bones? (--ik-errors writes every frame's)")
          .describe());
}

// A warning, once, for the first bone of the first frame whose length differs from the rig's by
// more than kBoneLengthRatio: poses still match (lengths are ignored), but the capture is of
// a hand of other proportions.
void warn_of_lengths(const Motion& capture, const Motion& fitted, const std::string& rig,
                     const std::string& source, std::vector<std::string>& warnings) {
  if (capture.frames.empty()) return;
  const MotionFrame& a = capture.frames.front();
  const MotionFrame& b = fitted.frames.front();
  for (std::size_t c = 0; c < a.chains.size(); ++c) {
    for (std::size_t k = 0; k < a.chains[c].vectors.size(); ++k) {
      const double ratio =
          a.chains[c].vectors[k].coords.norm() / b.chains[c].vectors[k].coords.norm();
      if (ratio <= kBoneLengthRatio && ratio >= 1 / kBoneLengthRatio) continue;
      warnings.push_back(
          Error({source, 0},
                "warning: bone " + std::to_string(k + 1) + " of chain " + std::to_string(c) +
                    " is " + fixed(ratio, 3) + " times as long as rig '" + rig + "''s (past " +
                    fixed(kBoneLengthRatio, 2) +
                    "): a hand of other proportions; judge its replay by the fingertip in the "
                    "chain's root frame")
              .describe());
      return;
    }
  }
}

// The capture's joints of each rig chain: the rig's own, and where the chain ends at a skeleton
// joint's rest place (rig-import skeleton --tip) that joint after them, as a skeleton's chain
// would otherwise end at its last joint's End Site, which a joint with a child lacks (a tip
// that is that End Site, "JOINT End Site" as the readers name it, ends the chain already).
std::vector<std::vector<std::string>> capture_joints(
    const Rig& rig, const std::vector<std::vector<std::string>>& chains) {
  std::vector<std::vector<std::string>> joints = chains;
  for (std::vector<std::string>& names : joints) {
    const std::string end = rig_chain(rig, names).points.back().name;
    for (const EndEffector& effector : rig.end_effectors) {
      if (effector.name == end && effector.point == EndEffector::Point::SkeletonJoint &&
          effector.site != names.back() + " End Site")
        names.push_back(effector.site);
    }
  }
  return joints;
}

ConvertResult fit_onto_rig(const ConvertRequest& request, MotionFormat format) {
  MotionConversion conversion = request.conversion;
  conversion.rig.clear();
  const Rig rig = read_rig_file(request.conversion.rig);
  const std::vector<std::vector<std::string>>& chains = request.conversion.options.chains;
  // Chains already drawn are matched in order; skeletal motion has them found by the rig's names.
  if (format == MotionFormat::Vectors) {
    conversion.options.chains.clear();
  } else {
    conversion.options.chains = capture_joints(rig, chains);
  }
  VecFile capture = read_motion_as_vectors(request.input, conversion);
  const std::vector<IkFrame> frames =
      fit_rig_to_capture(rig, capture.motion, chains, request.input);
  std::vector<RigPose> poses;
  for (const IkFrame& frame : frames) poses.push_back(fitted_pose(rig, frame));
  ConvertResult result;
  result.warnings = capture.warnings;
  result.motion =
      rig_poses_to_vectors(rig, poses, capture.motion.frame_time, chains, request.input);
  const double frame_time = frame_time_or_default(capture.motion.frame_time);
  result.coordinates = ik_table(rig, frames, frame_time, request.input);
  result.residuals = residual_table(frames, frame_time, request.input);
  warn_of_residual(frames, capture.motion, rig.name, request.input, result.warnings);
  warn_of_lengths(capture.motion, result.motion, rig.name, request.input, result.warnings);
  return result;
}

}  // namespace

ConvertResult convert_motion(const ConvertRequest& request) {
  const MotionFormat format = motion_format(request.input, request.conversion.format);
  const bool fitting = !request.conversion.rig.empty() && format != MotionFormat::Mot;
  if (request.conversion.options.chains.empty() && (fitting || format != MotionFormat::Vectors)) {
    throw Error({request.input, 0}, "no chain to extract: name one with --chain");
  }
  if ((!request.ik.empty() || !request.ik_errors.empty()) && !fitting) {
    throw Error({request.input, 0},
                "joint angles already: --ik and --ik-errors are for motion fitted onto the rig");
  }
  ConvertResult result;
  if (fitting) {
    result = fit_onto_rig(request, format);
  } else {
    VecFile file = read_motion_as_vectors(request.input, request.conversion);
    result.motion = std::move(file.motion);
    result.warnings = std::move(file.warnings);
  }
  result.files.push_back({request.output, format_vec(result.motion, request.output_unit)});
  if (!request.ik.empty())
    result.files.push_back({request.ik, format_mot(*result.coordinates, "inverse_kinematics")});
  if (!request.ik_errors.empty())
    result.files.push_back({request.ik_errors, format_mot(*result.residuals, "ik_errors")});
  return result;
}

}  // namespace sinew
