#pragma once
// Line ends, as every sinew text reader takes them: LF, or CRLF (the CR a blank). A file whose
// lines end in CR alone (classic Mac OS) would read as one long line and fail far from the
// cause, so it is refused at once, saying why and how to convert it.

#include <string>
#include <string_view>

namespace sinew {

// An Error at `file_name`:1 where the first line of `text` ends in a CR alone.
void check_line_ends(const std::string& file_name, std::string_view text);

}  // namespace sinew
