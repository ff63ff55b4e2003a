#pragma once
// train-controller's command line: every option, declared over the shared vocabulary
// (options.h), and the request they make (app/train.h). tools/train-controller/main.cpp runs it;
// the fuzzer parses it as the tool does.

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/train.h"
#include "tools/common/file_roles.h"
#include "tools/common/options.h"
#include "tools/common/progress_bar.h"

namespace sinew::train_controller_command {

struct Args {
  TrainRequest request;
  std::string optimizer = optimizer_name(training_evolution_settings().optimizer);
  std::string cma_covariance = covariance_name(training_evolution_settings().cma_covariance);
  std::string inputs = "pose";
  std::string input_scaling = "standardize";
  std::string outputs = "activations";
  bool whole_rig = false;
  ForceOptions forces;
  bool teacher = false;
  TeacherSettings teaching;
  bool quiet = false;
  FileRoles files;
};

void Configure(CLI::App& app, Args& args);
// The request the options make: the choices spelt as names parsed, the muscles' values split.
void complete_request(Args& args);
// The progress line after each generation: the best and mean fitness, the evaluation rate and
// the time left of `request`'s generations.
std::function<void(const EvolutionState&, const GenerationReport&)> progress_line(
    ProgressBar& progress, const TrainRequest& request);

}  // namespace sinew::train_controller_command
