#pragma once
// Line ends, as every sinew text reader takes them: LF, or CRLF (the CR a blank). A file whose
// lines end in CR alone (classic Mac OS) would read as one long line and fail far from the
// cause, so it is refused at once, saying why and how to convert it; so is one that is not text
// at all (a NUL byte: binary data, or UTF-16), saying so rather than blaming its line ends.

#include <string>
#include <string_view>

namespace sinew {

// An Error where `text` holds a NUL byte (at its line), or has CRs and no LF (at line 1).
void check_line_ends(const std::string& file_name, std::string_view text);

}  // namespace sinew
