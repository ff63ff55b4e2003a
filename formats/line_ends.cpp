#include "formats/line_ends.h"

#include <algorithm>

#include "lib/core/error.h"

namespace sinew {

void check_line_ends(const std::string& file_name, std::string_view text) {
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n');
    throw Error({file_name, static_cast<int>(line)},
                "not a text file: a NUL byte at byte " + std::to_string(nul + 1) +
                    " (binary data, or text in UTF-16: sinew reads ASCII or UTF-8 text)");
  }
  // Classic Mac OS: CRs for line ends and no LF anywhere (a CR here and there among LFs is
  // the parser's to judge).
  if (text.find('\n') != std::string_view::npos || text.find('\r') == std::string_view::npos)
    return;
  throw Error({file_name, 1},
              "its lines end in CR alone (classic Mac OS); sinew reads LF or CRLF line ends: "
              "convert it first, e.g. tr '\\r' '\\n' < OLD > NEW");
}

}  // namespace sinew
