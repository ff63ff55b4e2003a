#pragma once
// An advisory lock on a file a run keeps updating (train-controller's --population-file), so
// that two runs given one file do not take turns overwriting it: the lock is flock(2) on a
// lock file beside it, "NAME.lock", which holds the locking process's id. The kernel drops the
// lock when the process ends, however it ends, so a lock file a killed run left behind does not
// stop the next run.

#include <string>

namespace sinew {

class FileLock {
 public:
  // Locks `path` for this process; a lock another process holds is an Error naming `path` and
  // that process's id, at once (no waiting).
  explicit FileLock(const std::string& path);
  ~FileLock();  // unlocks and removes the lock file
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace sinew
