#include "formats/nesting_depth.h"

#include "lib/core/error.h"

namespace sinew {

void fail_nesting(const std::string& file_name, int line) {
  throw Error({file_name, line}, "nests deeper than " + std::to_string(kMaxNesting) +
                                     " levels: not a file sinew reads (its parser would recurse "
                                     "past its stack)");
}

void check_json_nesting(const std::string& file_name, std::string_view text) {
  int depth = 0, line = 1;
  bool quoted = false, escaped = false;
  for (const char c : text) {
    if (c == '\n') {
      ++line;
    } else if (quoted) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) fail_nesting(file_name, line);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace sinew
