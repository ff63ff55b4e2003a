// hull-gen: bone meshes in, one convex hull per bone out, with its mass properties.

#include <string>
#include <vector>

#include "app/hull.h"
#include "formats/text_file.h"
#include "tools/common/hull_gen_command.h"
#include "tools/common/tool_main.h"

namespace {

using sinew::hull_gen_command::Args;

int Run(Args& args) {
  args.files.check();
  sinew::hull_gen_command::complete_request(args);
  std::vector<std::string> warnings;
  const std::vector<sinew::OutputFile> files = sinew::make_hulls(args.request, &warnings);
  sinew::print_warnings("hull-gen", warnings);
  sinew::write_files_atomically(files);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "hull-gen",
                               "Convex hull and mass properties of each bone mesh.",
                               sinew::hull_gen_command::Configure, Run);
}
