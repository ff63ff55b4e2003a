#pragma once
// The thesis's training motion format (appendix C; .vec, or .trn as the thesis named it):
// per frame, vector chains with their coords, direction angles, start points and end point.
// sinew's extensions (<unit=...>, <frametime=...>, <rootframe>) are described in
// formats/vec.md.

#include <string>
#include <vector>

#include "lib/motion/vector_chain.h"

namespace sinew {

struct VecFile {
  Motion motion;  // in metres, whatever the file's unit
  // Inconsistencies the reader resolved, each once per file: "file:line: warning: ...".
  std::vector<std::string> warnings;
};

// Parses motion text; `file_name` is used in messages. A file without <unit=...> is read in
// the unit of which `unitless_units_per_metre` make a metre (100: the thesis wrote cm; see
// MocapOptions::units_per_metre for why not metres per unit). Where a vector's coords, pos and
// dcosines disagree, the two that agree win (appendix C's sample repeats y in place of z in
// its coords) and a warning says so; where no two agree, and for any malformed input, a
// sinew::Error with file and line.
VecFile parse_vec(const std::string& file_name, std::string_view text,
                  double unitless_units_per_metre = 100);
VecFile read_vec_file(const std::string& path, double unitless_units_per_metre = 100);

// The text of `motion` in `unit` ("m", "cm" or "mm"), with <unit=...> and, where known,
// <frametime=...> and each chain's <rootframe>.
std::string format_vec(const Motion& motion, const std::string& unit = "m");

}  // namespace sinew
