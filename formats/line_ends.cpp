#include "formats/line_ends.h"

#include "lib/core/error.h"

namespace sinew {

void check_line_ends(const std::string& file_name, std::string_view text) {
  const std::size_t end = text.find_first_of("\r\n");
  if (end == std::string_view::npos || text[end] == '\n') return;
  if (end + 1 < text.size() && text[end + 1] == '\n') return;
  throw Error({file_name, 1},
              "its lines end in CR alone (classic Mac OS); sinew reads LF or CRLF line ends: "
              "convert it first, e.g. tr '\\r' '\\n' < OLD > NEW");
}

}  // namespace sinew
