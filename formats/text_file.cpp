#include "formats/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <unistd.h>

#include "lib/core/error.h"

namespace sinew {

std::string read_text_file(const std::string& path) {
  if (path == "-") {
    std::ostringstream contents;
    contents << std::cin.rdbuf();
    return contents.str();
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error({path, 0}, std::string("cannot open: ") + std::strerror(errno));
  std::string contents((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw Error({path, 0}, "cannot read");
  return contents;
}

namespace {

// `contents` in a temporary beside `path`; its name, or an Error naming `path`.
std::string write_temporary(const std::string& path, const std::string& contents) {
  std::string temporary = path + ".tmp" + std::to_string(getpid());
  std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
  if (!file) throw Error({path, 0}, std::string("cannot write: ") + std::strerror(errno));
  file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  file.close();
  if (!file) {
    std::remove(temporary.c_str());
    throw Error({path, 0}, "cannot write (disk full?)");
  }
  return temporary;
}

void write_standard_output(const std::string& contents) {
  std::cout.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  std::cout.flush();
  if (!std::cout) throw Error("cannot write to standard output");
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  write_files_atomically({{path, contents}});
}

void write_files_atomically(const std::vector<OutputFile>& files) {
  std::vector<std::pair<std::string, std::string>> written;  // (temporary, path)
  auto remove_written = [&written] {
    for (const auto& [temporary, path] : written) std::remove(temporary.c_str());
  };
  try {
    for (const OutputFile& file : files) {
      if (file.path != "-")
        written.emplace_back(write_temporary(file.path, file.contents), file.path);
    }
  } catch (const Error&) {
    remove_written();
    throw;
  }
  for (std::size_t i = 0; i < written.size(); ++i) {
    if (std::rename(written[i].first.c_str(), written[i].second.c_str()) != 0) {
      const int error = errno;
      written.erase(written.begin(), written.begin() + static_cast<std::ptrdiff_t>(i));
      remove_written();
      throw Error({written.front().second, 0},
                  std::string("cannot write: ") + std::strerror(error));
    }
  }
  for (const OutputFile& file : files) {
    if (file.path == "-") write_standard_output(file.contents);
  }
}

}  // namespace sinew
