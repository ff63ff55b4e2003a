// pose-query: compare two poses of vector chains, or find a pose in a motion (thesis §5.7,
// tables 5.3-5.5).

#include <string>

#include "formats/text_file.h"
#include "tools/common/pose_query_command.h"
#include "tools/common/tool_main.h"

namespace {

using sinew::pose_query_command::Args;

int Run(const Args& args) {
  auto warn = [](const std::string& warning) { sinew::print_warnings("pose-query", {warning}); };
  // Through the outputs' writer, which fails on a full disk or a closed pipe (/dev/full).
  sinew::write_files_atomically(
      {{"-", args.command == "compare" ? sinew::compare_report(args.compare, warn)
                                       : sinew::find_report(args.find, warn)}});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "pose-query",
                               "Compare poses of vector chains, or find a pose in a motion.",
                               sinew::pose_query_command::Configure, Run);
}
