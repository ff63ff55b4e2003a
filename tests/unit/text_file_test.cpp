#include "formats/text_file.h"

#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include "error_text.h"
#include "formats/file_lock.h"

using namespace sinew;
namespace fs = std::filesystem;

namespace {

// A fresh folder of its own for each test, removed at the end.
struct ScratchFolder {
  fs::path path = fs::temp_directory_path() / ("sinew_text_file_test_" + std::to_string(getpid()) +
                                               "_" + std::to_string(counter()++));
  ScratchFolder() { fs::create_directories(path); }
  ~ScratchFolder() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
  static int& counter() {
    static int n = 0;
    return n;
  }
};

std::string contents_of(const std::string& path) { return read_text_file(path); }

fs::perms mode_of(const std::string& path) { return fs::status(path).permissions(); }

// The id of a process that has ended (a child that exited and was waited for).
pid_t dead_pid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

}  // namespace

TEST_CASE("writing follows a symbolic link: its target rewritten, the link kept", "[text_file]") {
  ScratchFolder folder;
  write_file_atomically(folder / "target.vec", "old\n");
  fs::create_symlink("target.vec", folder / "link.vec");
  write_file_atomically(folder / "link.vec", "new\n");
  CHECK(fs::is_symlink(folder / "link.vec"));
  CHECK(contents_of(folder / "target.vec") == "new\n");
  CHECK(contents_of(folder / "link.vec") == "new\n");
}

TEST_CASE("a file rewritten keeps its mode; a new one gets the usual", "[text_file]") {
  ScratchFolder folder;
  write_file_atomically(folder / "a.sh", "1\n");
  fs::permissions(folder / "a.sh", fs::perms::owner_all | fs::perms::group_read);
  write_file_atomically(folder / "a.sh", "2\n");
  CHECK(mode_of(folder / "a.sh") == (fs::perms::owner_all | fs::perms::group_read));
  CHECK(contents_of(folder / "a.sh") == "2\n");
  const mode_t mask = umask(022);
  write_file_atomically(folder / "b.txt", "b\n");
  umask(mask);
  CHECK(mode_of(folder / "b.txt") == (fs::perms::owner_read | fs::perms::owner_write |
                                      fs::perms::group_read | fs::perms::others_read));
}

TEST_CASE("a killed run's temporaries are removed, a live process's kept", "[text_file]") {
  ScratchFolder folder;
  const std::string dead = folder / ("out.vec.tmp" + std::to_string(dead_pid()));
  const std::string live = folder / "out.vec.tmp1";  // init's: alive as long as the machine
  const std::string other = folder / "other.vec.tmp999999999";
  for (const std::string& path : {dead, live, other}) std::ofstream(path) << "partial";
  write_file_atomically(folder / "out.vec", "done\n");
  CHECK_FALSE(fs::exists(dead));
  CHECK(fs::exists(live));
  CHECK(fs::exists(other));  // another output's: left to a run writing it
  CHECK(contents_of(folder / "out.vec") == "done\n");
}

TEST_CASE("outputs are all or none: one that cannot be written leaves none", "[text_file]") {
  ScratchFolder folder;
  write_file_atomically(folder / "kept.vec", "before\n");
  CHECK(test::error_text([&] {
          write_files_atomically(
              {{folder / "kept.vec", "after\n"}, {folder / "no-such-folder/b.bvh", "b"}});
        }).find("no-such-folder/b.bvh: cannot write: No such file or directory") !=
        std::string::npos);
  CHECK(contents_of(folder / "kept.vec") == "before\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder.path)) ++entries;
  CHECK(entries == 1);  // no temporary left
}

TEST_CASE("same_file: one file by any spelling or link; files to come by their paths",
          "[text_file]") {
  ScratchFolder folder;
  write_file_atomically(folder / "a.vec", "a\n");
  fs::create_symlink("a.vec", folder / "link.vec");
  fs::create_directories(folder / "sub");
  CHECK(same_file(folder / "a.vec", folder / "sub/../a.vec"));
  CHECK(same_file(folder / "a.vec", folder / "link.vec"));
  CHECK_FALSE(same_file(folder / "a.vec", folder / "b.vec"));
  CHECK(same_file(folder / "new.vec", folder / "sub/../new.vec"));
  CHECK_FALSE(same_file(folder / "new.vec", folder / "other.vec"));
  CHECK_FALSE(same_file("-", "-"));
}

TEST_CASE("a folder given as a file is an error naming it", "[text_file]") {
  ScratchFolder folder;
  CHECK(test::error_text([&] { read_text_file(folder.path.string()); }) ==
        folder.path.string() + ": is a folder, not a file");
}

TEST_CASE("a file locked by one run refuses a second, naming the first", "[text_file]") {
  ScratchFolder folder;
  {
    FileLock lock(folder / "pop.gao");
    CHECK(test::error_text([&] { FileLock second(folder / "pop.gao"); }) ==
          folder / "pop.gao" + ": in use by another run (process " + std::to_string(getpid()) +
              ", holding " + folder / "pop.gao.lock" + "): give each run its own file");
  }
  CHECK_FALSE(fs::exists(folder / "pop.gao.lock"));  // removed with the lock
  FileLock again(folder / "pop.gao");                // and free again
}
