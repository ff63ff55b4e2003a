// mocap-to-vectors: skeletal motion in, the per-frame vector chains of thesis §5.4.3 and
// appendix C out.

#include "formats/text_file.h"
#include "tools/common/mocap_to_vectors_command.h"
#include "tools/common/tool_main.h"

namespace {

using sinew::mocap_to_vectors_command::Args;

int Run(Args& args) {
  args.files.check();
  sinew::mocap_to_vectors_command::complete_request(args);
  const sinew::ConvertResult result = sinew::convert_motion(args.request);
  sinew::print_warnings("mocap-to-vectors", result.warnings);
  sinew::write_files_atomically(result.files);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "mocap-to-vectors",
                               "Per-frame vector chains (thesis appendix C) from skeletal motion.",
                               sinew::mocap_to_vectors_command::Configure, Run);
}
