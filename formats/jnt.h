#pragma once
// The thesis's joint file (.jnt, appendix C): each joint's name, type, the two bodies it
// joins and its frame as a Maya matrix (centimetres, world space). See formats/jnt.md.

#include <optional>
#include <string>
#include <vector>

#include "lib/rig/rig_records.h"

namespace sinew {

// The type names of the .jnt and .rig files: revjnt, sphjnt, fixjnt, d6jnt.
std::string joint_type_name(JointType type);
std::optional<JointType> joint_type_from_name(const std::string& name);

// Parses .jnt text; `file_name` is used in messages. Malformed input is a sinew::Error with
// file and line. Joint names are unique; actors are not checked against any body here.
std::vector<JointRecord> parse_jnt(const std::string& file_name, const std::string& text);
std::vector<JointRecord> read_jnt_file(const std::string& path);

std::string format_jnt(const std::vector<JointRecord>& joints);

}  // namespace sinew
