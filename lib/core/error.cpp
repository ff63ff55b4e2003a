#include "lib/core/error.h"

namespace sinew {

std::string Error::describe() const {
  std::string text;
  if (!where_.file.empty()) {
    text += where_.file;
    if (where_.line > 0) text += ":" + std::to_string(where_.line);
    text += ": ";
  }
  return text + what();
}

}  // namespace sinew
