// simulate: a rig driven by muscle activations (a table, constants, or a controller network
// replaying a motion) in the physics engine; the replay as vector chains, BVH, glTF, an activation
// table, an activation plot and the fingertip's path.

#include <string>

#include "formats/text_file.h"
#include "tools/common/progress_bar.h"
#include "tools/common/simulate_command.h"
#include "tools/common/tool_main.h"

namespace {

using sinew::simulate_command::Args;

int Run(Args& args) {
  args.files.check();
  sinew::simulate_command::complete_request(args);
  sinew::SimulateRequest& request = args.request;
  // A progress line on a terminal, every simulated second of motion.
  sinew::ProgressBar progress(args.quiet);
  request.on_frame = [&progress](int frame, int frames) {
    progress.show("frame " + std::to_string(frame + 1) + "/" + std::to_string(frames));
  };
  const sinew::SimulateResult result = sinew::simulate_rig(request);
  progress.finish();
  sinew::print_warnings("simulate", result.warnings);
  sinew::write_files_atomically(result.files);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "simulate",
                               "Replay a rig driven by its muscles in the physics engine (MuJoCo).",
                               sinew::simulate_command::Configure, Run);
}
