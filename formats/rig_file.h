#pragma once
// The rig file (.rig): rig-import's output, the trainer's and simulator's input; the whole
// Rig in SI units. See formats/rig.md.

#include <string>

#include "lib/rig/rig.h"

namespace sinew {

// Parses a rig file; `file_name` is used in messages. Malformed input — including names
// that do not resolve, bodies out of parent-first order, a frame that is not a rotation —
// is a sinew::Error with file and line.
Rig parse_rig(const std::string& file_name, const std::string& text);
Rig read_rig_file(const std::string& path);

// The text of a rig file. Numbers round-trip: format_rig(parse_rig(format_rig(r))) ==
// format_rig(r).
std::string format_rig(const Rig& rig);

}  // namespace sinew
