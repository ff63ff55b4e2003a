// rig-import: hulls, joints, muscle locators and an end effector in, one rig file out; or a
// MuJoCo model (MJCF) in, one rig file out.

#include <string>
#include <vector>

#include "formats/text_file.h"
#include "tools/common/rig_import_command.h"
#include "tools/common/rig_import_old_form.h"
#include "tools/common/tool_main.h"

namespace {

namespace command = sinew::rig_import_command;
using command::Args;

int Run(const Args& args) {
  args.files.check();
  std::vector<std::string> warnings;
  const std::vector<sinew::OutputFile> files =
      args.thesis_command->parsed() ? sinew::import_thesis_rig(command::thesis_request(args))
      : args.skeleton_command->parsed()
          ? sinew::import_skeleton_rig(command::skeleton_request(args), &warnings)
          : sinew::import_mjcf_rig(command::mjcf_request(args));
  sinew::print_warnings("rig-import", warnings);
  sinew::write_files_atomically(files);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> words = rig_import_words(argc, argv);
  std::vector<char*> pointers;
  for (std::string& word : words) pointers.push_back(word.data());
  return sinew::run_tool<Args>(static_cast<int>(pointers.size()), pointers.data(), "rig-import",
                               "A rig from the thesis's files, a skeleton file or a MuJoCo model.",
                               command::Configure, Run);
}
