#include "tools/common/train_controller_command.h"

#include <algorithm>
#include <cstdio>

namespace sinew::train_controller_command {

void Configure(CLI::App& app, Args& args) {
  TrainRequest& r = args.request;
  FileRoles& files = args.files;
  files.input(app.add_option("rig", r.rig, "rig file (.rig, rig-import's output)"))->required();
  files
      .input(app.add_option("motions", r.motions,
                            "captured motions to train on (.vec, mocap-to-vectors's output)"))
      ->required();
  files.output(
      app.add_option("-o,--output", r.output, "network file to write (.net): the best controller"));

  app.add_option("--optimizer", args.optimizer,
                 "ga: the thesis's GA / evolution strategy; cmaes: CMA-ES")
      ->check(CLI::IsMember({"ga", "cmaes"}));
  app.add_option("--population", r.evolution.population, "population size (CMA-ES: λ)")
      ->check(whole_within(2, 100000));
  app.add_option("--generations", r.exit.generations, "generations to evaluate in this run")
      ->check(whole_within(1, 1000000));
  add_seed(app, r.evolution.seed);
  app.add_option("--threads", r.threads,
                 "evaluation threads (0: every core); any count gives the same result")
      ->check(whole_within(0, 4096));
  app.add_option("--elite", r.evolution.ga.elite_fraction,
                 "GA: fraction of the population passed on unchanged")
      ->check(within(0, 1));
  app.add_option("--mutation", r.evolution.ga.mutation_probability,
                 "GA: probability that a gene is mutated (the thesis's run: 0.0175)")
      ->check(within(0, 1));
  app.add_option("--crossover", r.evolution.ga.crossover_probability,
                 "GA: single-point crossover probability")
      ->check(within(0, 1));
  app.add_option("--init-range", r.evolution.init_range, "initial weights are uniform in ±this")
      ->check(non_negative());
  app.add_option("--init-sigma", r.evolution.init_sigma, "initial mutation step size (CMA-ES: σ0)")
      ->check(positive());
  app.add_option("--sigma-floor", r.evolution.ga.sigma_floor, "GA: least mutation step size")
      ->check(non_negative());
  app.add_option("--cma-covariance", args.cma_covariance,
                 "CMA-ES: full covariance, or diagonal (sep-CMA-ES)")
      ->check(CLI::IsMember({"full", "diagonal"}));
  app.add_option("--cma-eigen-interval", r.evolution.cma_eigen_interval,
                 "CMA-ES: generations between eigendecompositions (0: Hansen's default)")
      ->check(whole_within(0));
  app.add_option("--target-fitness", r.exit.target_fitness,
                 "stop once the best fitness reaches this (fitness is −error)")
      ->check(finite());
  app.add_option("--stagnation", r.exit.stagnation,
                 "stop after this many generations without improvement (0: never)")
      ->check(whole_within(0));
  app.add_option("--stagnation-tolerance", r.exit.stagnation_tolerance,
                 "an improvement must exceed this to count")
      ->check(non_negative());

  app.add_option("--hidden", r.spec.design.hidden,
                 "hidden neurons, per hidden layer (comma-separated; the thesis: 30; 0: no "
                 "hidden layer, the inputs straight to the outputs)")
      ->delimiter(',')
      ->check(whole_within(0, 100000));
  app.add_option("--inputs", args.inputs,
                 "what the network reads: pose vectors, the end effector (§6.4.2), or the "
                 "rig's joint coordinates (the capture's by inverse kinematics)")
      ->check(CLI::IsMember({"pose", "end-effector", "coordinates"}));
  app.add_option("--window", r.spec.design.input.window,
                 "frames in the input window (time-series predictor)")
      ->check(whole_within(1, 1000));
  app.add_option("--spacing", r.spec.design.input.spacing, "frames between the window's frames")
      ->check(whole_within(1, 1000));
  app.add_option("--lead", r.spec.design.input.lead,
                 "frames past t where the window ends (0: the thesis's, ends at t)")
      ->check(whole_within(0, 1000));
  app.add_flag("--state-feedback", r.spec.design.input.state_feedback,
               "also feed the simulated pose back into the network");
  app.add_flag("--velocity-feedback", r.spec.design.input.velocity_feedback,
               "also feed the simulated pose's change over the last frame back into the network");
  app.add_flag("--relative-window", r.spec.design.input.relative_window,
               "the window's captured poses less the simulated pose: where the capture is from "
               "the finger, not where either is");
  app.add_flag("--recurrent", r.spec.design.input.recurrent,
               "also feed the network's previous outputs into its hidden layer");
  add_pose_space(app, r.spec.pose_space);
  app.add_option("--input-scaling", args.input_scaling,
                 "the input layer: standardize each input over the training clips (mean 0, "
                 "deviation 1), or "
                 "none (inputs passed on as they are)")
      ->check(CLI::IsMember({"standardize", "none"}));
  app.add_option("--network-outputs", args.outputs,
                 "what the network gives: its muscles' activations, or its joints' accelerations "
                 "that the muscles' least-effort activations meet (the tracker's static "
                 "optimisation, every frame)")
      ->check(CLI::IsMember({"activations", "accelerations"}));
  app.add_option("--acceleration-range", r.spec.design.acceleration_range,
                 "with --network-outputs accelerations: the outputs span ±this, rad/s²")
      ->check(positive());
  app.add_flag("--whole-rig", args.whole_rig,
               "one network for the whole rig instead of one per finger");
  app.add_flag("--threshold-genes", r.spec.design.threshold_genes,
               "evolve the neurons' thresholds too (default: weights only)");

  app.add_option("--pose-weight", r.spec.options.objective.weights.pose,
                 "weight of the pose term (eq. 5.24)")
      ->check(non_negative());
  app.add_option("--end-effector-weight", r.spec.options.objective.weights.end_effector,
                 "weight of the end-effector term (eq. 5.30-5.32)")
      ->check(non_negative());
  app.add_option("--variety-weight", r.spec.options.objective.weights.variety,
                 "weight of the motion variety penalty (eq. 5.34-5.36)")
      ->check(non_negative());
  app.add_option("--velocity-weight", r.spec.options.objective.weights.velocity,
                 "weight of the velocity term (§6.5), per rad/s")
      ->check(non_negative());
  app.add_option("--variety-offset", r.spec.options.objective.variety_offset,
                 "frame offset d of the variety penalty (eq. 5.34)")
      ->check(whole_within(1, 100000));
  app.add_option("--effort-weight", r.spec.options.objective.weights.effort,
                 "weight of the effort term: the mean of a² over the muscles and frames")
      ->check(non_negative());
  app.add_flag(
      "--teacher", args.teacher,
      "teach the networks by the tracker first (simulate --track's activations on each clip, "
      "fitted by L-BFGS, then --teacher-rounds of DAgger), and evolve from the taught genes");
  app.add_option("--teacher-rounds", args.teaching.rounds,
                 "DAgger rounds of the teacher: the student drives, the tracker labels the states "
                 "it visits")
      ->check(whole_within(0, 100));
  app.add_option("--teacher-rollouts", args.teaching.rollouts,
                 "per clip and DAgger round, how many times the student drives it (the first "
                 "as it is, the others with --teacher-noise on its activations)")
      ->check(whole_within(1, 100));
  app.add_option("--teacher-noise", args.teaching.noise,
                 "standard deviation of the Gaussian noise on the student's activations in the "
                 "extra rollouts, so that the tracker labels states around its path")
      ->check(within(0, 1));
  app.add_option("--teacher-ridge", args.teaching.fit.ridge,
                 "the teacher's weight penalty (ridge · ‖genes‖² / genes beside the fit's mean "
                 "squared miss): larger keeps the weights the samples barely tell apart small "
                 "(with --inputs coordinates --network-outputs accelerations: 1e-4)")
      ->check(non_negative());
  add_tracker_options(app, args.teaching.tracker);
  add_substeps(app, r.spec.options.physics.substeps);
  add_constraints(app, r.spec.options.physics.constraints);
  add_base_and_start(app, r.spec.options.base, r.spec.options.start);
  add_muscle_model(app, r.spec.options.drive.model);
  add_force_options(app, args.forces);

  CLI::Option* population =
      files.output(app.add_option("--population-file", r.population_file,
                                  "write the population here (.gao) after every generation (a "
                                  "second run using it meanwhile is refused)"));
  files.updates(files.input(app.add_option(
                    "--resume", r.resume, "continue the run saved in this population file (.gao)")),
                population);
  add_old_spelling(app, "--export-best",
                   files.output(app.add_option("--best-out", r.best_out,
                                               "also the best chromosome (.gas, what --from-best "
                                               "reads)")));
  files.output(app.add_option(
      "--baseline", r.baseline,
      "also the best constant activations on the clips (the baseline a trained network "
      "must beat), as an "
      "activation table (.sto) for simulate --activations"));
  app.add_option("--baseline-generations", r.baseline_generations,
                 "CMA-ES generations (population 16) of the --baseline search (on MyoHand's index "
                 "finger, 40 left "
                 "its fitness a third worse than 150, where three seeds agree)")
      ->check(whole_within(1, 100000));
  files.output(app.add_option(
      "--log", r.log,
      "write the fitness log here (CSV: best, mean, worst and terms per generation)"));
  files.output(add_plot(app, r.plot));
  files.input(app.add_option("--from-best", r.from_best,
                             "train nothing: write the network of this saved chromosome (.gas, "
                             "--best-out's), given the rig, motions and network options it was "
                             "trained with"));
  add_quiet(app, args.quiet);
  app.add_flag("--print-architecture", r.print_architecture,
               "print the networks' layer sizes and the chromosome size, and stop");
  app.callback([&args, &app] {
    if (!args.request.print_architecture && args.request.output.empty())
      throw CLI::RequiredError("--output");
    // Declared here rather than by CLI11's excludes(), which would note it in seven helps.
    if (args.request.from_best.empty()) return;
    for (const char* training : {"--resume", "--teacher", "--population-file", "--best-out",
                                 "--baseline", "--log", "--plot"}) {
      if (app.count(training) > 0) throw CLI::ExcludesError("--from-best", training);
    }
  });
}

void complete_request(Args& args) {
  TrainRequest& r = args.request;
  parse_optimizer(args.optimizer, r.evolution.optimizer);
  parse_covariance(args.cma_covariance, r.evolution.cma_covariance);
  parse_input_kind(args.inputs, r.spec.design.input.kind);
  parse_controller_output(args.outputs, r.spec.design.output);
  r.spec.standardize_inputs = args.input_scaling == "standardize";
  r.spec.design.per_finger = !args.whole_rig;
  if (r.spec.design.hidden == std::vector<int>{0}) r.spec.design.hidden.clear();
  set_drive_forces(args.forces, r.spec.options.drive);
  if (args.teacher) r.teacher = args.teaching;
}

std::function<void(const EvolutionState&, const GenerationReport&)> progress_line(
    ProgressBar& progress, const TrainRequest& request) {
  return [&progress, &request, seconds = 0.0, evaluations = 0LL, done = 0](
             const EvolutionState& state, const GenerationReport& report) mutable {
    seconds += report.seconds;
    evaluations += report.evaluations;
    ++done;
    const GenerationRecord& last = state.history.back();
    char line[160];
    std::snprintf(line, sizeof line,
                  "generation %d  best %.4g  mean %.4g  %.0f evaluations/s  %s left", state.epoch,
                  last.best, last.mean, evaluations / std::max(seconds, 1e-9),
                  duration_text(seconds / done * (request.exit.generations - done)).c_str());
    progress.show(line);
  };
}

}  // namespace sinew::train_controller_command
