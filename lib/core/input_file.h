#pragma once
// The checks every input file gets before a reader or library parses it, with one message
// each: a file that cannot be opened, a folder given as a file, an empty file (at line 1, as
// for a file whose first line is wrong).

#include <string>

namespace sinew {

// An Error naming `path` where it cannot be read as a file; `empty_ok` leaves an empty file to
// the reader (standard input, formats where empty means "none").
void check_input_file(const std::string& path, bool empty_ok = false);

}  // namespace sinew
