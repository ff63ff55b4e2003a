// The command line of every tool: the input is a command line, split into words at white space,
// its first word the tool ("simulate" or "$ROOT/build/bin/simulate", as a golden case's cmd
// file has it; an input naming no tool is skipped). The tool's own options are declared by its
// own Configure() (tools/<tool>/main.cpp, built in here with its main renamed) over the shared
// vocabulary (tools/common/options.h), parsed as run_tool() parses them, the files they name
// checked (FileRoles::check(): outputs naming inputs), and the request built from them where a
// tool builds it before any work (rig-import, train-controller). Nothing is run.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/convert.h"
#include "app/hull.h"
#include "app/import.h"
#include "app/query.h"
#include "app/simulate.h"
#include "app/train.h"
#include "formats/bone_meshes.h"
#include "formats/jnt.h"
#include "formats/joint_map.h"
#include "formats/length_unit.h"
#include "formats/option_text.h"
#include "formats/text_file.h"
#include "formats/vec.h"
#include "fuzz/fuzz_target.h"
#include "tools/common/file_roles.h"
#include "tools/common/options.h"
#include "tools/common/progress_bar.h"
#include "tools/common/tool_main.h"
#include "tools/rig-import/old_form.h"
#include "tools/train-controller/mpi_session.h"

// Each tool's main.cpp in a namespace of its own (their Args and Configure share names), its
// headers already included above; main() renamed, never called.
#define main tool_main
namespace hull_gen {
#include "tools/hull-gen/main.cpp"
}
namespace mocap_to_vectors {
#include "tools/mocap-to-vectors/main.cpp"
}
namespace pose_query {
#include "tools/pose-query/main.cpp"
}
namespace rig_import {
#include "tools/rig-import/main.cpp"
}
namespace simulate {
#include "tools/simulate/main.cpp"
}
namespace train_controller {
#include "tools/train-controller/main.cpp"
}
#undef main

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
    parse_as<hull_gen::Args>(tool, words, hull_gen::Configure,
                             [](hull_gen::Args& args) { args.files.check(); });
  } else if (tool == "mocap-to-vectors") {
    parse_as<mocap_to_vectors::Args>(tool, words, mocap_to_vectors::Configure,
                                     [](mocap_to_vectors::Args& args) { args.files.check(); });
  } else if (tool == "pose-query") {
    parse_as<pose_query::Args>(tool, words, pose_query::Configure, [](pose_query::Args&) {});
  } else if (tool == "rig-import") {
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    parse_as<rig_import::Args>(tool, rig_import_words(static_cast<int>(argv.size()), argv.data()),
                               rig_import::Configure, [](rig_import::Args& args) {
                                 args.files.check();
                                 if (args.thesis_command->parsed()) {
                                   rig_import::thesis_request(args);
                                 } else if (args.skeleton_command->parsed()) {
                                   rig_import::skeleton_request(args);
                                 } else {
                                   rig_import::mjcf_request(args);
                                 }
                               });
  } else if (tool == "simulate") {
    parse_as<simulate::Args>(tool, words, simulate::Configure,
                             [](simulate::Args& args) { args.files.check(); });
  } else if (tool == "train-controller") {
    parse_as<train_controller::Args>(tool, words, train_controller::Configure,
                                     [](train_controller::Args& args) {
                                       args.files.check();
                                       train_controller::complete_request(args);
                                     });
  }
  return 0;
}
