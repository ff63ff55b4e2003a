#include "fuzz/fuzz_target.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace sinew::fuzz {
namespace {

// $TMPDIR/sinew-fuzz-PID, made on first use and removed at exit (the name is never freed: the
// exit handler runs after the statics made before it are gone).
const std::string& process_folder() {
  static const std::string* folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path path = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                                 ("sinew-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(path);
    return new std::string(path.string());
  }();
  static const bool removed_at_exit = std::atexit([] {
                                        std::error_code ignored;
                                        std::filesystem::remove_all(*folder, ignored);
                                      }) == 0;
  (void)removed_at_exit;
  return *folder;
}

}  // namespace

InputFile::InputFile(const std::uint8_t* data, std::size_t size, const std::string& name)
    : folder_(process_folder()), path_(folder_ + "/" + name) {
  std::ofstream file(path_, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  file.close();
  if (!file) throw std::runtime_error("fuzz: cannot write " + path_);  // not the reader's fault
}

InputFile::~InputFile() { std::remove(path_.c_str()); }

std::string source_root() { return SINEW_SOURCE_DIR; }

}  // namespace sinew::fuzz
