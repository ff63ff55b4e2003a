// The command line of every tool: the input is a command line, split into words at white space,
// its first word the tool ("simulate" or "$ROOT/build/bin/simulate", as a golden case's cmd
// file has it; an input naming no tool is skipped). The tool's own options are declared by its
// Configure() (tools/common/<tool>_command.h) over the shared vocabulary (tools/common/options.h),
// parsed as run_tool() parses them, the files they name checked (FileRoles::check(): outputs
// naming inputs), and the request built from them where a tool builds it before any work that
// reads no file (rig-import, simulate, train-controller). Nothing is run.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/fuzz_target.h"
#include "tools/common/hull_gen_command.h"
#include "tools/common/mocap_to_vectors_command.h"
#include "tools/common/options.h"
#include "tools/common/pose_query_command.h"
#include "tools/common/rig_import_command.h"
#include "tools/common/rig_import_old_form.h"
#include "tools/common/simulate_command.h"
#include "tools/common/tool_main.h"
#include "tools/common/train_controller_command.h"

namespace {

// Parses `words` as the tool `name` does (its Configure(), on the App run_tool() makes), then
// calls `finish`: the checks and the request building the tool does before its work. A usage
// error, and an Error in a value, are clean refusals.
template <class Args, class Configure, class Finish>
void parse_as(const std::string& name, std::vector<std::string> words, Configure configure,
              Finish finish) {
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  CLI::App app("fuzz", name);
  sinew::prepare_app(app, name);
  Args args;
  configure(app, args);
  try {
    sinew::parse_command_line(app, static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {  // a usage error, --help and --version too
    return;
  } catch (const sinew::UsageError&) {
    return;
  }
  try {
    finish(args);
  } catch (const sinew::UsageError&) {
  } catch (const sinew::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream text(sinew::fuzz::text_of(data, size));
  std::vector<std::string> words;
  for (std::string word; text >> word;) words.push_back(word);
  if (words.empty()) return 0;
  const std::string tool = std::filesystem::path(words[0]).filename().string();
  words[0] = tool;
  if (tool == "hull-gen") {
    parse_as<sinew::hull_gen_command::Args>(tool, words, sinew::hull_gen_command::Configure,
                                            [](sinew::hull_gen_command::Args& args) {
                                              args.files.check();
                                              sinew::hull_gen_command::complete_request(args);
                                            });
  } else if (tool == "mocap-to-vectors") {
    parse_as<sinew::mocap_to_vectors_command::Args>(
        tool, words, sinew::mocap_to_vectors_command::Configure,
        [](sinew::mocap_to_vectors_command::Args& args) { args.files.check(); });
  } else if (tool == "pose-query") {
    parse_as<sinew::pose_query_command::Args>(tool, words, sinew::pose_query_command::Configure,
                                              [](sinew::pose_query_command::Args&) {});
  } else if (tool == "rig-import") {
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    parse_as<sinew::rig_import_command::Args>(
        tool, rig_import_words(static_cast<int>(argv.size()), argv.data()),
        sinew::rig_import_command::Configure, [](sinew::rig_import_command::Args& args) {
          args.files.check();
          if (args.thesis_command->parsed()) {
            sinew::rig_import_command::thesis_request(args);
          } else if (args.skeleton_command->parsed()) {
            sinew::rig_import_command::skeleton_request(args);
          } else {
            sinew::rig_import_command::mjcf_request(args);
          }
        });
  } else if (tool == "simulate") {
    parse_as<sinew::simulate_command::Args>(tool, words, sinew::simulate_command::Configure,
                                            [](sinew::simulate_command::Args& args) {
                                              args.files.check();
                                              sinew::simulate_command::complete_request(args);
                                            });
  } else if (tool == "train-controller") {
    parse_as<sinew::train_controller_command::Args>(
        tool, words, sinew::train_controller_command::Configure,
        [](sinew::train_controller_command::Args& args) {
          args.files.check();
          sinew::train_controller_command::complete_request(args);
        });
  }
  return 0;
}
