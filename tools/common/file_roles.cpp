#include "tools/common/file_roles.h"

#include <algorithm>

#include "formats/text_file.h"
#include "tools/common/usage_error.h"

namespace sinew {
namespace {

// How a message names an option: "-o" for "-o,--output", else its long name or positional.
std::string option_name(const CLI::Option* option) {
  if (option->get_positional()) return option->get_name();
  const std::vector<std::string>& shorts = option->get_snames();
  return shorts.empty() ? option->get_name() : "-" + shorts.front();
}

}  // namespace

CLI::Option* FileRoles::input(CLI::Option* option) {
  inputs_.push_back(option);
  return option;
}

CLI::Option* FileRoles::output(CLI::Option* option) {
  outputs_.push_back(option);
  return option;
}

void FileRoles::updates(CLI::Option* input, CLI::Option* output) {
  updates_.emplace_back(input, output);
}

void FileRoles::check() const {
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    for (const std::string& path : outputs_[o]->results()) {
      for (CLI::Option* input : inputs_) {
        if (std::count(updates_.begin(), updates_.end(), std::pair{input, outputs_[o]}) > 0)
          continue;
        for (const std::string& read : input->results()) {
          if (same_file(path, read)) {
            throw UsageError(option_name(outputs_[o]) + " " + path + " names an input (" +
                             option_name(input) + " " + read +
                             "): an output must not replace an input");
          }
        }
      }
      for (std::size_t other = 0; other < o; ++other) {
        for (const std::string& written : outputs_[other]->results()) {
          if (path == "-" && written == "-") {
            throw UsageError(option_name(outputs_[other]) + " - and " + option_name(outputs_[o]) +
                             " - both write to standard output: one output at most may");
          }
          if (same_file(path, written)) {
            throw UsageError(option_name(outputs_[other]) + " " + written + " and " +
                             option_name(outputs_[o]) + " " + path +
                             " name one file: each output needs a file of its own");
          }
        }
      }
    }
  }
}

}  // namespace sinew
