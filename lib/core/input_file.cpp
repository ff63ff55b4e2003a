#include "lib/core/input_file.h"

#include <cerrno>
#include <cstring>

#include <sys/stat.h>

#include "lib/core/error.h"

namespace sinew {

void check_input_file(const std::string& path, bool empty_ok) {
  struct stat status {};
  if (stat(path.c_str(), &status) != 0)
    throw Error({path, 0}, std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(status.st_mode)) throw Error({path, 0}, "is a folder, not a file");
  if (!empty_ok && S_ISREG(status.st_mode) && status.st_size == 0)
    throw Error({path, 1}, "empty file");
}

}  // namespace sinew
