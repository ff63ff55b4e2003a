#include "formats/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lib/core/error.h"
#include "lib/core/input_file.h"

namespace sinew {

namespace {

std::uint64_t size_limit = kDefaultInputSizeLimit;

// All of `in`, in chunks, refused once past the limit (a device or a pipe has no size to check
// before).
std::string read_bounded(std::istream& in, const std::string& name) {
  std::string contents;
  std::vector<char> chunk(1 << 16);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    contents.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (contents.size() > size_limit)
      throw Error({name, 0}, "more than " + std::to_string(size_limit) +
                                 " bytes, the input limit (--max-input-size raises it)");
  }
  if (in.bad()) throw Error({name, 0}, "cannot read");
  return contents;
}

}  // namespace

void set_input_size_limit(std::uint64_t bytes) { size_limit = bytes; }

std::string read_text_file(const std::string& path) {
  if (path == "-") return read_bounded(std::cin, "<stdin>");
  check_input_file(path, true);  // empty: each format says what that means for it
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error({path, 0}, std::string("cannot open: ") + std::strerror(errno));
  return read_bounded(file, path);
}

namespace {

// Where writing `path` lands: the file a symbolic link names (followed link after link, as
// open() would), so that rewriting a linked output updates its target and keeps the link.
// More than 40 links in a row (a loop) is an Error, as open() fails with ELOOP.
std::filesystem::path write_target(const std::string& path) {
  std::filesystem::path target = path;
  std::error_code error;
  for (int links = 0; std::filesystem::is_symlink(target, error); ++links) {
    if (links == 40)
      throw Error({path, 0}, "cannot write: a loop of symbolic links (or more than 40 in a row)");
    const std::filesystem::path next = std::filesystem::read_symlink(target, error);
    if (error) break;
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  return target;
}

// The temporary a run with process id `pid` writes `target` through: "NAME.tmpPID" beside it.
std::string temporary_name(const std::filesystem::path& target, long pid) {
  return target.string() + ".tmp" + std::to_string(pid);
}

// Removes the temporaries of `target` that runs no longer alive left behind (killed between
// writing and renaming); a live process's are its own business.
void remove_dead_temporaries(const std::filesystem::path& target) {
  const std::filesystem::path folder =
      target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  const std::string prefix = target.filename().string() + ".tmp";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(digits);
    if (pid > 0 && pid != getpid() && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      std::filesystem::remove(entry.path(), error);
  }
}

// Flushes a folder to the disk: a rename is durable against power loss only once its folder
// is. Best effort: the file itself was synced, and a folder that cannot be opened or synced
// (some network file systems) leaves the rename in place all the same.
void sync_folder(const std::filesystem::path& folder) {
  const int fd = open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  fsync(fd);
  close(fd);
}

// `contents` in a temporary beside `target`, with the mode `target` has (or a new file's), on
// the disk; its name, or an Error naming `path`. A failure removes the temporary.
std::string write_temporary(const std::string& path, const std::filesystem::path& target,
                            const std::string& contents) {
  remove_dead_temporaries(target);
  const std::string temporary = temporary_name(target, getpid());
  struct stat existing {};
  const bool replaces = stat(target.c_str(), &existing) == 0;
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw Error({path, 0}, std::string("cannot write: ") + std::strerror(errno));
  const char* data = contents.data();
  std::size_t left = contents.size();
  bool written = !replaces || fchmod(fd, existing.st_mode & 07777) == 0;
  while (written && left > 0) {
    const ssize_t n = write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    written = n > 0;
    if (written) {
      data += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  const int error = written ? 0 : errno;
  written = written && fsync(fd) == 0;
  written = close(fd) == 0 && written;
  if (!written) {
    std::remove(temporary.c_str());
    throw Error({path, 0}, std::string("cannot write: ") +
                               (error != 0 ? std::strerror(error) : "the disk refused it (full?)"));
  }
  return temporary;
}

void write_standard_output(const std::string& contents) {
  std::cout.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  std::cout.flush();
  if (!std::cout) throw Error("cannot write to standard output");
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  if (a == "-" || b == "-") return false;
  struct stat sa {
  }, sb{};
  const bool a_exists = stat(a.c_str(), &sa) == 0, b_exists = stat(b.c_str(), &sb) == 0;
  if (a_exists && b_exists) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  if (a_exists != b_exists) return false;
  std::error_code error;
  const auto resolved = [&error](const std::string& path) {
    return std::filesystem::weakly_canonical(std::filesystem::absolute(write_target(path), error),
                                             error);
  };
  return resolved(a) == resolved(b);
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  write_files_atomically({{path, contents}});
}

void write_files_atomically(const std::vector<OutputFile>& files) {
  struct Written {
    std::string temporary, path;
    std::filesystem::path target;
  };
  std::vector<Written> written;
  auto remove_written = [&written](std::size_t from) {
    for (std::size_t i = from; i < written.size(); ++i) std::remove(written[i].temporary.c_str());
  };
  try {
    for (const OutputFile& file : files) {
      if (file.path == "-") continue;
      const std::filesystem::path target = write_target(file.path);
      // Found before any output is renamed into place: rename() would refuse it after others.
      std::error_code error;
      if (std::filesystem::is_directory(target, error))
        throw Error({file.path, 0}, "cannot write: it is a folder");
      written.push_back({write_temporary(file.path, target, file.contents), file.path, target});
    }
  } catch (const Error&) {
    remove_written(0);
    throw;
  }
  for (std::size_t i = 0; i < written.size(); ++i) {
    if (std::rename(written[i].temporary.c_str(), written[i].target.c_str()) != 0) {
      const int error = errno;
      remove_written(i);
      throw Error({written[i].path, 0}, std::string("cannot write: ") + std::strerror(error));
    }
    sync_folder(written[i].target.parent_path());
  }
  for (const OutputFile& file : files) {
    if (file.path == "-") write_standard_output(file.contents);
  }
}

CreatedCheckpoints::CreatedCheckpoints(const std::vector<std::string>& paths) {
  std::error_code error;
  for (const std::string& path : paths) {
    if (!path.empty() && path != "-" && !std::filesystem::exists(path, error))
      created_.push_back(path);
  }
}

CreatedCheckpoints::~CreatedCheckpoints() {
  std::error_code error;
  for (const std::string& path : created_) std::filesystem::remove(path, error);
}

}  // namespace sinew
