// train-controller: evolve the controller network whose muscle activations make the rig
// reproduce the captured motion (thesis §5.3–5.6), and write it as a .net file.

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/mpi_session.h"
#include "formats/text_file.h"
#include "tools/common/progress_bar.h"
#include "tools/common/tool_main.h"
#include "tools/common/train_controller_command.h"

namespace {

using sinew::train_controller_command::Args;

// The MPI ranks of this run (app/mpi_session.h), from main.
sinew::MpiSession* mpi = nullptr;

// The run's summary, each line after the tool's name.
void print_summary(const std::string& summary) {
  std::istringstream lines(summary);
  for (std::string line; std::getline(lines, line);)
    std::cout << "train-controller: " << line << "\n";
}

int Run(Args& args) {
  args.files.check();
  sinew::train_controller_command::complete_request(args);
  sinew::TrainRequest& request = args.request;
  const bool worker = sinew::spread_over_ranks(*mpi, request);
  sinew::ProgressBar progress(args.quiet || worker);
  request.on_generation = sinew::train_controller_command::progress_line(progress, request);
  // A run that fails leaves none of the checkpoints it created (an interrupted one ends normally);
  // MPI workers write none.
  sinew::CreatedCheckpoints checkpoints(
      worker ? std::vector<std::string>{}
             : std::vector<std::string>{request.log, request.population_file});
  const sinew::TrainResult result = sinew::train_controller(request);
  progress.finish();
  if (worker) return 0;  // rank 0 reports and writes
  sinew::print_warnings("train-controller", result.warnings);
  // --print-architecture writes to standard output, through the writer that fails on a full one.
  sinew::write_files_atomically(request.print_architecture
                                    ? std::vector<sinew::OutputFile>{{"-", result.architecture}}
                                    : result.files);
  checkpoints.keep();
  if (!args.quiet && !request.print_architecture) print_summary(result.summary);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  sinew::MpiSession session(argc, argv);
  mpi = &session;
  return sinew::run_tool<Args>(
      argc, argv, "train-controller",
      "Evolve a controller network that makes the rig reproduce captured motion.",
      sinew::train_controller_command::Configure, Run);
}
