// train-controller: evolve the controller network whose muscle activations make the rig
// reproduce the captured motion (thesis §5.3–5.6), and write it as a .net file.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "formats/controller_summary.h"
#include "formats/fitness_log.h"
#include "formats/gao.h"
#include "formats/gas.h"
#include "formats/mot.h"
#include "formats/muscle_table.h"
#include "formats/net.h"
#include "formats/numbers.h"
#include "formats/rig_file.h"
#include "formats/text_file.h"
#include "formats/vec.h"
#include "lib/control/capture_check.h"
#include "lib/control/input_scaling.h"
#include "lib/training/constant_baseline.h"
#include "lib/training/training_problem.h"
#include "tools/common/progress_bar.h"
#include "tools/common/tool_main.h"

namespace {

struct Args {
  std::string rig;
  std::vector<std::string> motions;
  std::string output;
  // evolution
  sinew::EvolutionSettings evolution = sinew::training_evolution_settings();
  std::string optimizer = sinew::optimizer_name(evolution.optimizer);
  long long seed = 1;
  int generations = sinew::ExitCriteria().generations;
  std::string target_fitness;
  int stagnation = 0;
  double stagnation_tolerance = 0;
  int threads = 0;
  std::string cma_covariance = sinew::covariance_name(evolution.cma_covariance);
  // network
  std::vector<int> hidden = sinew::ControllerDesign().hidden;
  std::string inputs = "pose";
  sinew::InputModel input = sinew::ControllerDesign().input;
  std::string pose_space = "auto";
  std::string input_scaling = "standardize";
  bool whole_rig = false;
  bool threshold_genes = false;
  // objective and physics
  sinew::ObjectiveSettings objective;
  int substeps = sinew::PhysicsOptions().substeps;
  std::string base = sinew::base_reference_name(sinew::BaseReference::FirstFrame);
  std::string start = sinew::start_pose_name(sinew::StartPose::Captured);
  std::string baseline;
  int baseline_generations = 150;
  std::string muscle_model = sinew::muscle_model_name(sinew::TrainingOptions().muscle_model);
  double force = 0;
  // files
  std::string population_file, resume, export_best, log, plot;
  bool quiet = false;
  bool print_architecture = false;
};

void Configure(CLI::App& app, Args& args) {
  app.add_option("rig", args.rig, "rig file (.rig, rig-import's output)")->required();
  app.add_option("motions", args.motions, "captured motions to train on (.vec, mocap-to-vectors's output)")->required();
  app.add_option("-o,--output", args.output, "network file to write (.net): the best controller");

  app.add_option("--optimizer", args.optimizer, "ga: the thesis's GA / evolution strategy; cmaes: CMA-ES")
      ->check(CLI::IsMember({"ga", "cmaes"}));
  app.add_option("--population", args.evolution.population, "population size (CMA-ES: λ)")->check(CLI::Range(2, 100000));
  app.add_option("--generations", args.generations, "generations to evaluate in this run")->check(CLI::Range(1, 1000000));
  app.add_option("--seed", args.seed, "random seed: the same seed gives the same run")->check(CLI::NonNegativeNumber);
  app.add_option("--threads", args.threads, "evaluation threads (0: every core); any count gives the same result")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--elite", args.evolution.ga.elite_fraction, "GA: fraction of the population passed on unchanged")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--mutation", args.evolution.ga.mutation_probability,
                 "GA: probability that a gene is mutated (the thesis's run: 0.0175)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--crossover", args.evolution.ga.crossover_probability, "GA: single-point crossover probability")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--init-range", args.evolution.init_range, "initial weights are uniform in ±this")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--init-sigma", args.evolution.init_sigma, "initial mutation step size (CMA-ES: σ0)")
      ->check(CLI::PositiveNumber);
  app.add_option("--sigma-floor", args.evolution.ga.sigma_floor, "GA: least mutation step size")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--cma-covariance", args.cma_covariance, "CMA-ES: full covariance, or diagonal (sep-CMA-ES)")
      ->check(CLI::IsMember({"full", "diagonal"}));
  app.add_option("--cma-eigen-interval", args.evolution.cma_eigen_interval,
                 "CMA-ES: generations between eigendecompositions (0: Hansen's default)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--target-fitness", args.target_fitness, "stop once the best fitness reaches this (fitness is −error)");
  app.add_option("--stagnation", args.stagnation, "stop after this many generations without improvement (0: never)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--stagnation-tolerance", args.stagnation_tolerance, "an improvement must exceed this to count")
      ->check(CLI::NonNegativeNumber);

  app.add_option("--hidden", args.hidden, "hidden neurons, per hidden layer (comma-separated; the thesis: 30)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  app.add_option("--inputs", args.inputs, "what the network reads: pose vectors, or the end effector (§6.4.2)")
      ->check(CLI::IsMember({"pose", "end-effector"}));
  app.add_option("--window", args.input.window, "frames in the input window (time-series predictor)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--spacing", args.input.spacing, "frames between the window's frames")->check(CLI::Range(1, 1000));
  app.add_option("--lead", args.input.lead, "frames past t where the window ends (0: the thesis's, ends at t)")
      ->check(CLI::Range(0, 1000));
  app.add_flag("--state-feedback", args.input.state_feedback, "also feed the simulated pose back into the network");
  app.add_flag("--recurrent", args.input.recurrent, "also feed the network's previous outputs into its hidden layer");
  app.add_option("--pose-space", args.pose_space,
                 "frame of the inputs and the pose objective: the chain root's frame, its root vector's, or the "
                 "world (auto: root-frame where the motion carries root frames, else root-vector)")
      ->check(CLI::IsMember({"auto", "root-frame", "root-vector", "global"}));
  app.add_option("--input-scaling", args.input_scaling,
                 "the input layer: standardize each input over the training clips (mean 0, deviation 1), or "
                 "none (inputs passed on as they are)")
      ->check(CLI::IsMember({"standardize", "none"}));
  app.add_flag("--whole-rig", args.whole_rig, "one network for the whole rig instead of one per finger");
  app.add_flag("--threshold-genes", args.threshold_genes, "evolve the neurons' thresholds too (default: weights only)");

  app.add_option("--pose-weight", args.objective.weights.pose, "weight of the pose term (eq. 5.24)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--end-effector-weight", args.objective.weights.end_effector,
                 "weight of the end-effector term (eq. 5.30-5.32)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--variety-weight", args.objective.weights.variety, "weight of the motion variety penalty (eq. 5.34-5.36)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--velocity-weight", args.objective.weights.velocity, "weight of the velocity term (§6.5), per rad/s")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--variety-offset", args.objective.variety_offset, "frame offset d of the variety penalty (eq. 5.34)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--substeps", args.substeps, "physics steps per motion frame")->check(CLI::Range(1, 1000));
  app.add_option("--base", args.base, "how the motion's first chain moves the kinematic base: first-frame (it starts at rest and follows the capture's changes: a capture of another skeleton) or rig-rest (the capture is this rig's own, mocap-to-vectors --rig on its joint angles: the base goes where the capture has it)")
      ->check(CLI::IsMember({"first-frame", "rig-rest"}));
  app.add_option("--start", args.start, "where a replay of --motion starts: captured (at rest in the clip's first pose: the rig's joint angles whose chain points as the clip's first frame does) or rest (the rig's rest pose)")
      ->check(CLI::IsMember({"captured", "rest"}));
  app.add_option("--muscle-model", args.muscle_model, "muscle force model (simulate --model)")
      ->check(CLI::IsMember({"via-point", "straight", "thesis"}));
  app.add_option("--force", args.force, "force magnitude F of every muscle, newtons (0: each muscle's own)")
      ->check(CLI::NonNegativeNumber);

  app.add_option("--population-file", args.population_file, "write the population here (.gao) after every generation");
  app.add_option("--resume", args.resume, "continue the run saved in this population file (.gao)");
  app.add_option("--export-best", args.export_best, "write the best chromosome here (.gas)");
  app.add_option("--baseline", args.baseline,
                 "also the best constant activations on the clips (the baseline a trained network must beat), as an "
                 "activation table (.sto) for simulate --activations");
  app.add_option("--baseline-generations", args.baseline_generations,
                 "CMA-ES generations (population 16) of the --baseline search (on MyoHand's index finger, 40 left "
                 "its fitness a third worse than 150, where three seeds agree)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--log", args.log, "write the fitness log here (CSV: best, mean, worst and terms per generation)");
  app.add_option("--plot", args.plot, "write the fitness plot here (SVG)");
  app.add_flag("-q,--quiet", args.quiet, "no progress line on the terminal and no summary");
  app.add_flag("--print-architecture", args.print_architecture,
               "print the networks' layer sizes and the chromosome size, and stop");
  app.callback([&args] {
    if (!args.print_architecture && args.output.empty()) throw CLI::RequiredError("--output");
  });
}

// The design the options say, for motions whose chains are `clips`' first frame's.
sinew::ControllerDesign controller_design(const Args& args, const std::vector<sinew::Motion>& clips) {
  sinew::ControllerDesign design;
  design.input = args.input;
  sinew::parse_input_kind(args.inputs, design.input.kind);
  if (args.pose_space == "auto") {
    design.input.space = sinew::supported_pose_space(clips);
  } else {
    sinew::parse_pose_space(args.pose_space, design.input.space);
  }
  design.hidden = args.hidden;
  design.per_finger = !args.whole_rig;
  design.threshold_genes = args.threshold_genes;
  return design;
}

// Fresh settings from the options, or the saved run to continue.
sinew::Evolution start_evolution(const Args& args, int gene_count, std::vector<std::string>& term_names) {
  if (args.resume.empty()) {
    sinew::EvolutionSettings settings = args.evolution;
    sinew::parse_optimizer(args.optimizer, settings.optimizer);
    sinew::parse_covariance(args.cma_covariance, settings.cma_covariance);
    settings.seed = static_cast<std::uint64_t>(args.seed);
    return sinew::Evolution(settings, gene_count);
  }
  sinew::GaoFile saved = sinew::read_gao_file(args.resume);
  if (saved.state.gene_count != gene_count) {
    throw sinew::Error({args.resume, 0}, "its chromosomes have " + std::to_string(saved.state.gene_count) +
                                             " genes, the controller " + std::to_string(gene_count) +
                                             ": resume with the rig, motions and network options it was trained with");
  }
  if (!saved.term_names.empty() && saved.term_names != term_names) {
    throw sinew::Error({args.resume, 0}, "its TERM NAMES are not this objective's");
  }
  return sinew::Evolution(std::move(saved.state));
}

int Run(const Args& args) {
  const sinew::Rig rig = sinew::read_rig_file(args.rig);
  std::vector<sinew::Motion> clips;
  for (const std::string& path : args.motions) {
    sinew::VecFile file = sinew::read_vec_file(path);
    for (const std::string& warning : file.warnings) std::cerr << "train-controller: " << warning << "\n";
    clips.push_back(std::move(file.motion));
  }
  const sinew::ControllerDesign design = controller_design(args, clips);
  sinew::Controller controller = sinew::design_controller(rig, sinew::chain_vector_counts(clips), design);
  if (args.input_scaling == "standardize") sinew::standardize_inputs(controller, clips);
  if (args.print_architecture) {
    std::cout << sinew::format_architecture(controller);
    return 0;
  }
  std::optional<double> target;
  if (!args.target_fitness.empty()) {
    target = sinew::parse_double(args.target_fitness);
    if (!target) throw sinew::Error({"--target-fitness", 0}, "'" + args.target_fitness + "' is not a number");
  }

  sinew::TrainingOptions options;
  options.physics.substeps = args.substeps;
  sinew::parse_base_reference(args.base, options.base);
  sinew::parse_start_pose(args.start, options.start);
  for (std::size_t c = 0; c < clips.size(); ++c) {
    for (const std::string& warning : sinew::check_capture_on_rig(rig, clips[c], options.start, args.motions[c])) {
      std::cerr << "train-controller: " << warning << "\n";
    }
  }
  options.muscle_model = *sinew::parse_muscle_model(args.muscle_model);
  if (args.force > 0) options.drive.force = args.force;
  options.objective = args.objective;
  options.objective.space = design.input.space;
  const int threads = sinew::thread_count(args.threads);
  sinew::TrainingProblem problem(rig, controller, clips, options, threads);
  std::vector<std::string> term_names = sinew::objective_term_names();
  sinew::Evolution evolution = start_evolution(args, problem.gene_count(), term_names);

  sinew::ExitCriteria exit;
  exit.generations = args.generations;
  exit.target_fitness = target;
  exit.stagnation = args.stagnation;
  exit.stagnation_tolerance = args.stagnation_tolerance;
  sinew::ProgressBar progress(args.quiet);
  const int first = evolution.state().epoch;
  double seconds = 0;
  long long evaluations = 0;
  const auto after_generation = [&](const sinew::EvolutionState& state, const sinew::GenerationReport& report) {
    if (!args.population_file.empty()) sinew::write_file_atomically(args.population_file, sinew::format_gao(state, term_names));
    if (!args.log.empty()) sinew::write_file_atomically(args.log, sinew::format_fitness_csv(state.history, term_names));
    seconds += report.seconds;
    evaluations += report.evaluations;
    const int done = state.epoch - first;
    const sinew::GenerationRecord& last = state.history.back();
    char line[160];
    std::snprintf(line, sizeof line, "generation %d/%d  best %.4g  mean %.4g  %.0f evaluations/s  %s left", state.epoch,
                  first + exit.generations, last.best, last.mean, evaluations / std::max(seconds, 1e-9),
                  sinew::duration_text(seconds / done * (exit.generations - done)).c_str());
    progress.show(line);
  };
  const sinew::ExitReason reason =
      evolution.run(exit, [&](const std::vector<double>& genes, int worker) { return problem.evaluate(genes, worker); },
                    threads, after_generation);
  progress.finish();

  const sinew::EvolutionState& state = evolution.state();
  sinew::Controller best = controller;
  best.set_genes(state.best->genes);
  if (!args.plot.empty()) {
    sinew::write_file_atomically(args.plot, sinew::format_fitness_plot(state.history, "fitness of " + rig.name));
  }
  if (!args.export_best.empty()) {
    sinew::write_file_atomically(args.export_best,
                                 sinew::format_gas({state.settings.population, state.best->slot, *state.best}));
  }
  std::string baseline_table;
  std::optional<sinew::ConstantBaseline> baseline;
  if (!args.baseline.empty()) {
    baseline = sinew::best_constant_activations(problem, args.baseline_generations, 16, args.seed, threads);
    const sinew::Motion& clip = problem.clip(0);
    const double frame_time = 1 / problem.options().physics.frame_rate;
    const std::vector<double> times = {0, frame_time * static_cast<double>(std::max<std::size_t>(clip.frames.size(), 2) - 1)};
    baseline_table = sinew::format_mot(sinew::muscle_table(rig, times, {baseline->activations, baseline->activations},
                                                           sinew::MuscleTableKind::Activation),
                                       rig.name + "_constant_activations");
  }
  sinew::write_file_atomically(args.output, sinew::format_net(best));
  if (baseline) sinew::write_file_atomically(args.baseline, baseline_table);
  if (!args.quiet) {
    const std::vector<double>& terms = state.best->evaluation.terms;
    std::cout << "train-controller: generation " << state.epoch << ": best fitness " << sinew::format_double(state.best->fitness())
              << " (";
    for (std::size_t t = 0; t < terms.size(); ++t) std::cout << (t ? ", " : "") << term_names[t] << " " << sinew::format_double(terms[t]);
    std::cout << "); stopped because " << sinew::exit_reason_text(reason) << "\n";
    if (baseline) {
      std::cout << "train-controller: the best constant activations have fitness " << sinew::format_double(baseline->evaluation.fitness)
                << "\n";
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "train-controller",
                               "Evolve a controller network that makes the rig reproduce captured motion.", Configure,
                               Run);
}
