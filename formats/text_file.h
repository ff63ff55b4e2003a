#pragma once
// Reading whole input files and writing outputs so that a failed run leaves nothing behind.

#include <string>

namespace sinew {

// The contents of the file at `path`; "-" reads standard input. An unreadable file is a
// sinew::Error naming it.
std::string read_text_file(const std::string& path);

// Writes `contents` to `path` through a temporary file in the same folder, renamed over
// `path` only once everything is written: a reader never sees a half-written file, and a
// failure leaves none. "-" writes to standard output.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace sinew
