#pragma once
// The thesis's end-effector file (.end, appendix C): the point at the end of a joint chain,
// the body it lies on and the joint the chain starts from. See formats/end.md.

#include <string>

#include "lib/rig/rig_records.h"

namespace sinew {

// Parses .end text (exactly one <endeffectorpoint>); `file_name` is used in messages.
// Malformed input is a sinew::Error with file and line.
EndEffectorRecord parse_end(const std::string& file_name, const std::string& text);
EndEffectorRecord read_end_file(const std::string& path);

std::string format_end(const EndEffectorRecord& end_effector);

}  // namespace sinew
