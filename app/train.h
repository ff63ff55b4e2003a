#pragma once
// train-controller as one call: a rig and captured clips in, the evolved controller network
// (and its checkpoints, log, plot, best chromosome, constant baseline) out. The pipeline under
// it (design → standardise → problem → evolution) is one function the benchmarks and tests
// call as the tool does.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/text_file.h"
#include "lib/control/controller.h"
#include "lib/evolution/evolution.h"
#include "lib/training/teacher.h"
#include "lib/training/training_problem.h"

namespace sinew {

// What the network, objective and physics options say.
struct TrainingSpec {
  ControllerDesign design;              // its input.space is set from `pose_space`
  std::optional<PoseSpace> pose_space;  // empty: the clips' own (supported_pose_space)
  bool standardize_inputs = true;       // lib/control/input_scaling.h
  TrainingOptions options;              // physics, base, start, muscle model, drive, objective
};

// A training ready to run: the controller laid out for the rig and clips, and the problem
// that scores its chromosomes.
struct Training {
  Controller controller;
  std::unique_ptr<TrainingProblem> problem;
};
Training prepare_training(const Rig& rig, std::vector<Motion> clips, const TrainingSpec& spec,
                          int threads);

// How each generation is evaluated: the individuals not yet evaluated, by `evaluate`, on
// `threads` threads (evaluate_population; train-controller under mpirun spreads them over
// processes). Returns how many it evaluated.
using GenerationEvaluator =
    std::function<int(std::vector<Individual>& population, const Evaluator& evaluate, int threads)>;

// Runs `evolution` on the training's problem until `exit` says; `after_generation` (may be
// empty) sees each generation; `evaluate_all` (empty: evaluate_population) evaluates them.
ExitReason run_training(
    Training& training, Evolution& evolution, const ExitCriteria& exit, int threads,
    const std::function<void(const EvolutionState&, const GenerationReport&)>& after_generation,
    const GenerationEvaluator& evaluate_all = {});

struct TrainRequest {
  std::string rig;                   // .rig
  std::vector<std::string> motions;  // .vec clips
  TrainingSpec spec;
  EvolutionSettings evolution =
      training_evolution_settings();  // its seed too; ignored when resuming
  std::string resume;                 // .gao of the run to continue (empty: a fresh one)
  // .gas of a chromosome saved by an earlier run (--best-out): where given, nothing is
  // trained; its network is written, laid out by the rig, motions and options as that run's.
  std::string from_best;
  ExitCriteria exit;
  // Where given, the networks are first taught by the tracker (lib/training/teacher.h), and the
  // evolution starts from the taught genes.
  std::optional<TeacherSettings> teacher;
  int threads = 0;                  // 0: every core
  bool print_architecture = false;  // lay out the networks, and stop
  // Outputs (empty: not wanted). The population file and the log are rewritten after every
  // generation, by design (a run killed keeps its last checkpoint); the others at the end.
  std::string output, population_file, log, plot, best_out, baseline;
  int baseline_generations = 150;
  std::function<void(const EvolutionState&, const GenerationReport&)> on_generation;  // progress
  // Past one process (mpirun): how the generations are evaluated (empty: here, on `threads`),
  // and, for the processes that only evaluate, what to do instead of training: serve the
  // evaluations of the problem built as the training's (then nothing is written or reported).
  GenerationEvaluator evaluate_generation;
  std::function<void(const Evaluator& evaluate, int threads)> serve;
};

struct TrainResult {
  std::vector<std::string> warnings;  // "file:line: warning: ..."
  std::string architecture;           // print_architecture's text
  std::string summary;  // the run's last generation and why it stopped, the baseline's fitness
  std::vector<OutputFile> files;  // the network, plot, best chromosome, baseline table
};

// Reads the rig and clips, trains (writing the population file and log as it goes), and builds
// the final outputs; errors are sinew::Errors naming the file or option they come from.
TrainResult train_controller(const TrainRequest& request);

}  // namespace sinew
