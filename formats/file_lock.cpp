#include "formats/file_lock.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "lib/core/error.h"

namespace sinew {

FileLock::FileLock(const std::string& path) : lock_path_(path + ".lock") {
  fd_ = open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) throw Error({path, 0}, "cannot lock (" + lock_path_ + "): " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char pid[32] = {};
    const ssize_t n = pread(fd_, pid, sizeof pid - 1, 0);
    close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      const std::string holder = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "?";
      throw Error({path, 0}, "in use by another run (process " +
                                 holder.substr(0, holder.find('\n')) + ", holding " + lock_path_ +
                                 "): give each run its own file");
    }
    throw Error({path, 0}, "cannot lock (" + lock_path_ + "): " + std::strerror(error));
  }
  // The process id, for a second run's message (the lock holds without it).
  const std::string pid = std::to_string(getpid()) + "\n";
  const bool noted = ftruncate(fd_, 0) == 0 &&
                     pwrite(fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
  static_cast<void>(noted);
}

FileLock::~FileLock() {
  if (fd_ < 0) return;
  unlink(lock_path_.c_str());  // while locked, so that no run locks the file being removed
  close(fd_);
}

}  // namespace sinew
