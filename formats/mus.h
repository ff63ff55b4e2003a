#pragma once
// The thesis's muscle locator file (.mus, appendix C): muscle groups, each a list of
// strands (<muscle>), each an ordered path of locators from origin to insertion, every
// locator on one body with a Maya matrix (centimetres, world space). See formats/mus.md.

#include <string>
#include <vector>

#include "lib/rig/rig_records.h"

namespace sinew {

// Parses .mus text; `file_name` is used in messages. Accepts appendix C's closing
// </muscleaset> as well as </muscleset>. Each strand's locators come back sorted by order.
// Malformed input is a sinew::Error with file and line; segments are not checked against
// any body here.
std::vector<MuscleGroupRecord> parse_mus(const std::string& file_name, const std::string& text);
std::vector<MuscleGroupRecord> read_mus_file(const std::string& path);

// Writes </muscleset>, and height= only where a locator has one.
std::string format_mus(const std::vector<MuscleGroupRecord>& groups);

}  // namespace sinew
