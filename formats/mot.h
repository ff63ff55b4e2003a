#pragma once
// OpenSim motion and storage tables (.mot, .sto): a header ending in `endheader`, a line of
// column labels starting with `time`, then one row of numbers per time. See formats/mot.md.

#include <string>
#include <vector>

#include "lib/motion/rig_motion.h"

namespace sinew {

struct MotFile {
  CoordinateTable table;
  std::vector<std::string> warnings;  // "file:line: warning: ..."
};

// Parses a table; `file_name` is used in messages. A header without inDegrees reads angles
// as radians, with a warning. Malformed input is a sinew::Error with file and line.
MotFile parse_mot(const std::string& file_name, const std::string& text);
MotFile read_mot_file(const std::string& path);

// The text of `table` as an OpenSim storage file: the title `name`, version=1, nRows,
// nColumns (with time), inDegrees, endheader, tab-separated labels and rows, numbers in their
// shortest round-trip form. parse_mot reads it back to the same table. Column names must be
// single words (no blanks).
std::string format_mot(const CoordinateTable& table, const std::string& name);

}  // namespace sinew
