#include "formats/nesting_depth.h"

#include "lib/core/error.h"

namespace sinew {

void check_nesting_depth(const std::string& file_name, std::string_view text,
                         const NestingSyntax& syntax) {
  int depth = 0, line = 1;
  bool quoted = false, comment = false, escaped = false;
  for (const char c : text) {
    if (c == '\n') {
      ++line;
      comment = false;
      if (!syntax.escapes) quoted = false;  // an FBX string ends with its line
      continue;
    }
    if (comment) continue;
    if (quoted) {
      if (escaped) {
        escaped = false;
      } else if (syntax.escapes && c == '\\') {
        escaped = true;
      } else if (c == '"') {
        quoted = false;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
    } else if (syntax.comment != 0 && c == syntax.comment) {
      comment = true;
    } else if (syntax.open.find(c) != std::string_view::npos) {
      if (++depth > kMaxNesting) {
        throw Error({file_name, line}, "nests deeper than " + std::to_string(kMaxNesting) +
                                           " levels: not a file sinew reads (its parser would "
                                           "recurse past its stack)");
      }
    } else if (syntax.close.find(c) != std::string_view::npos) {
      --depth;
    }
  }
}

}  // namespace sinew
