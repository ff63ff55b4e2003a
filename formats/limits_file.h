#pragma once
// rig-import's limits file: per-joint limits, stiffness and damping that override the
// anatomical defaults, one JOINT.KEY=VALUE per line between <limits> and </limits>. See
// formats/limits.md.

#include <string>
#include <vector>

#include "lib/rig/rig_records.h"

namespace sinew {

// Parses a limits file; `file_name` is used in messages. Malformed input is a sinew::Error
// with file and line; joints and axes are not checked against any rig here.
std::vector<JointSetting> parse_limits(const std::string& file_name, const std::string& text);
std::vector<JointSetting> read_limits_file(const std::string& path);

std::string format_limits(const std::vector<JointSetting>& settings);

}  // namespace sinew
