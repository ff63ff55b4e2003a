#pragma once
// mocap-to-vectors as one call: motion in any format → the vector chains of thesis §5.4.3
// and appendix C, and, onto a rig, the rig's joint coordinates (inverse kinematics) with
// their residual per frame.

#include <optional>
#include <string>
#include <vector>

#include "formats/motion_input.h"
#include "formats/text_file.h"
#include "lib/motion/rig_motion.h"

namespace sinew {

struct ConvertRequest {
  std::string input;            // a path, or "-" with conversion.format
  MotionConversion conversion;  // chains, frames, rate, mirror, unit, map, animation, format, rig
  // The outputs' paths ("-": standard output; empty: not wanted): the chains (.vec), and for
  // a capture fitted onto the rig its coordinates (.mot) and residuals (.sto).
  std::string output, output_unit = "m", ik, ik_errors;
};

struct ConvertResult {
  Motion motion;                      // in metres
  std::vector<std::string> warnings;  // "file:line: warning: ...", each once
  // Where a capture (skeletal motion or chains) was fitted onto conversion.rig: its
  // coordinates per frame (ik_table), and per frame the fit's residual (time,
  // direction_rms_deg, direction_max_deg, points_rms_mm; lib/control/inverse_kinematics.h).
  std::optional<CoordinateTable> coordinates;
  std::optional<CoordinateTable> residuals;
  std::vector<OutputFile> files;  // every output asked for
};

// The warnings of a fit: a direction missed by more than this anywhere, or a capture's bone
// longer or shorter than the rig's by more than this ratio.
constexpr double kFitWarningDegrees = 1.0;
constexpr double kBoneLengthRatio = 1.25;

// Reads the motion; onto a rig, joint-angle tables drive it (rig_motion_to_vectors) and every
// other input is fitted onto it (fit_rig_to_capture: the capture's chains are found through
// the rig's joint names, mapped by conversion.options.joint_map), the chains then the rig's.
// --ik or --ik-errors for joint angles (nothing to fit) is an Error. Errors are sinew::Errors
// naming the file.
ConvertResult convert_motion(const ConvertRequest& request);

}  // namespace sinew
