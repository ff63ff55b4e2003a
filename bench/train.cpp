// bench-train: train-controller's defaults, the thesis configuration (population 50, 30
// hidden neurons, 32 generations, the time-series predictor's 27 inputs; §6.4: 6–7 hours in
// 2012) on the 308-frame sample clip. Prints the wall and CPU time of three runs (seeds 1–3)
// and, timed in the same run, the same number of bare physics steps; then how well the
// replays track the clip: the trained controllers (the defaults, sep-CMA-ES; the thesis's GA;
// full CMA-ES; with state feedback), a random network, the best constant activations, computed
// muscle control (the tracker) and networks taught by it (seeds 1-3; the last reading joint
// coordinates and giving accelerations, the MyoHand batch's),
// with the ratios of the baselines' errors to the trained ones; then generalisation: trained
// on part of the clip, replayed on the rest; last, each default against its alternative.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "app/train.h"
#include "bench/ratio.h"
#include "bench/training_timing.h"
#include "formats/motion_input.h"
#include "lib/control/input_scaling.h"
#include "lib/control/inverse_kinematics.h"
#include "lib/control/muscle_tracker.h"
#include "lib/evolution/evolution.h"
#include "lib/motion/rig_motion.h"
#include "lib/simulation/base_motion.h"
#include "lib/training/constant_baseline.h"
#include "lib/training/teacher.h"
#include "lib/training/tracking_error.h"
#include "lib/training/training_problem.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;
using namespace sinew::bench;

namespace {

// The sample motion's frames first..last (1-based; 0: the ends).
Motion sample_motion(long long first = 0, long long last = 0) {
  MotionConversion conversion;
  conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  if (first > 0) conversion.options.first_frame = first;
  if (last > 0) conversion.options.last_frame = last;
  return read_motion_as_vectors(test::sample_path("forefinger.bvh"), conversion).motion;
}

// One row of the tracking table: joint bends (°), fingertip (mm), pose differential (rad).
struct Tracking {
  double mcp = 0, pip = 0, dip = 0, tip = 0, pose = 0;
};

void print_tracking(const char* name, const Tracking& t) {
  std::printf("  %-36s %7.1f %7.1f %7.1f %9.1f %9.3f\n", name, t.mcp, t.pip, t.dip, t.tip, t.pose);
}

// The row of a replay (a blow-up scores the failure terms' pose and infinite errors).
Tracking tracking_of(const ClipOutcome& outcome, const Motion& clip) {
  if (outcome.blew_up) return {INFINITY, INFINITY, INFINITY, INFINITY, outcome.terms.pose};
  const TrackingError error = tracking_error(clip, outcome.chains);
  return {error.joint_rms_degrees[0], error.joint_rms_degrees[1], error.joint_rms_degrees[2],
          error.fingertip_rms_mm, outcome.terms.pose};
}

// Prints the row of a replay and returns it.
Tracking print_row(const char* name, const ClipOutcome& outcome, const Motion& clip) {
  if (outcome.blew_up) std::printf("  %-36s blew up: %s\n", name, outcome.failure.c_str());
  const Tracking t = tracking_of(outcome, clip);
  if (!outcome.blew_up) print_tracking(name, t);
  return t;
}

constexpr double Tracking::*kColumns[] = {&Tracking::mcp, &Tracking::pip, &Tracking::dip,
                                          &Tracking::tip, &Tracking::pose};

// Each column's statistic over `rows`: `of` takes the column's values.
Tracking column_wise(const std::vector<Tracking>& rows,
                     const std::function<double(std::vector<double>)>& of) {
  Tracking out;
  for (double Tracking::*field : kColumns) {
    std::vector<double> values;
    for (const Tracking& row : rows) values.push_back(row.*field);
    out.*field = of(std::move(values));
  }
  return out;
}

Tracking median_row(const std::vector<Tracking>& rows) { return column_wise(rows, median); }

// The median of each column, and the least and greatest.
void print_spread(const std::vector<Tracking>& rows) {
  print_tracking("  median", median_row(rows));
  print_tracking("  least", column_wise(rows, [](std::vector<double> v) {
                   return *std::min_element(v.begin(), v.end());
                 }));
  print_tracking("  greatest", column_wise(rows, [](std::vector<double> v) {
                   return *std::max_element(v.begin(), v.end());
                 }));
}

void print_header() {
  std::printf("  %-36s %7s %7s %7s %9s %9s\n", "controller", "MCP °", "PIP °", "DIP °", "tip mm",
              "pose rad");
}

// The training train-controller prepares for `clips` with `design` and `options`.
Training training_for(const Rig& rig, const std::vector<Motion>& clips,
                      const ControllerDesign& design, const TrainingOptions& options, int threads,
                      bool standardize = true) {
  TrainingSpec spec;
  spec.design = design;
  spec.options = options;
  spec.standardize_inputs = standardize;
  return prepare_training(rig, clips, spec, threads);
}

}  // namespace

int main() {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const int threads = thread_count(0);
  const Rig rig = test::forefinger_rig();
  const Motion clip = sample_motion();
  ControllerDesign design;
  design.input.space = supported_pose_space({clip});  // train-controller's --pose-space auto
  TrainingOptions options;
  const EvolutionSettings defaults = training_evolution_settings();
  Training training = training_for(rig, {clip}, design, options, threads);
  TrainingProblem& problem = *training.problem;
  const int generations = 32;
  std::printf(
      "train-controller's defaults, the thesis configuration: population %d, 30 hidden, %d "
      "generations, "
      "window %d frames %d apart ending %d past t, %s (%s), %zu frames, %d physics steps per "
      "frame, %d threads\n",
      defaults.population, generations, design.input.window, design.input.spacing,
      design.input.lead, optimizer_name(defaults.optimizer).c_str(),
      covariance_name(defaults.cma_covariance).c_str(), clip.frames.size(),
      options.physics.substeps, threads);

  // Speed: seeds 1, 2, 3, and the same number of bare steps after each.
  std::vector<double> wall, cpu, bare, bare_cpu;
  std::vector<Trained> runs;
  for (int seed = 1; seed <= 3; ++seed) {
    runs.push_back(train(training, seeded(defaults, seed), generations, threads));
    const Trained& run = runs.back();
    wall.push_back(run.seconds);
    cpu.push_back(run.cpu);
    const double cpu_start = cpu_seconds();
    bare.push_back(bare_steps_seconds(rig, problem.options().physics,
                                      run.evaluations * problem.steps_per_evaluation(), threads));
    bare_cpu.push_back(cpu_seconds() - cpu_start);
  }
  const Trained& first = runs.front();
  const double steps = static_cast<double>(first.evaluations * problem.steps_per_evaluation());
  std::printf("\nspeed (median of 3 runs, seeds 1-3)\n");
  std::printf("  training wall time      %8.2f s   (the thesis: 6-7 hours; target: < 15 s)\n",
              median(wall));
  std::printf(
      "  training CPU time       %8.2f s   all threads together (the machine is shared: wall time "
      "includes waiting)\n",
      median(cpu));
  std::printf("  evaluations             %8lld     %.0f per second\n", first.evaluations,
              first.evaluations / median(wall));
  std::printf(
      "  bare physics steps      %8.2f s   for the same %.0f steps (%.0f per second); training / "
      "bare = %.2f\n",
      median(bare), steps, steps / median(bare), median(wall) / median(bare));
  std::printf("  bare steps CPU time     %8.2f s   training CPU / bare CPU = %.2f\n",
              median(bare_cpu), median(cpu) / median(bare_cpu));
  print_ratio("training / bare physics, sample forefinger (defaults, the thesis configuration)",
              median(wall) / median(bare), "×", "the same number of bare physics steps", "<= 1.3");
  print_ratio("training CPU / bare physics CPU, sample forefinger", median(cpu) / median(bare_cpu),
              "×", "the same number of bare physics steps");

  // Quality on the whole clip.
  std::printf(
      "\ntracking the %zu-frame clip (RMS over frames; joint: the bend between the two bones)\n",
      clip.frames.size());
  print_header();
  std::vector<Tracking> trained;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string name = "trained, defaults, seed " + std::to_string(r + 1);
    trained.push_back(print_row(name.c_str(), problem.run(runs[r].state.best->genes, 0), clip));
  }
  print_spread(trained);
  // The thesis's GA with its own initial range and step size (EvolutionSettings' defaults).
  std::vector<Tracking> ga_rows;
  for (int seed = 1; seed <= 3; ++seed) {
    const Trained ga = train(training, seeded(EvolutionSettings(), seed), generations, threads);
    const std::string name = "trained, GA, seed " + std::to_string(seed);
    ga_rows.push_back(print_row(name.c_str(), problem.run(ga.state.best->genes, 0), clip));
  }
  print_spread(ga_rows);
  EvolutionSettings full = defaults;
  full.cma_covariance = CmaCovariance::Full;
  const Trained full_run = train(training, full, generations, threads);
  print_row("trained, CMA-ES (full covariance)", problem.run(full_run.state.best->genes, 0), clip);
  ControllerDesign feedback_design = design;
  feedback_design.input.state_feedback = true;
  Training feedback_training = training_for(rig, {clip}, feedback_design, options, threads);
  const Trained feedback = train(feedback_training, defaults, generations, threads);
  print_row("trained, with state feedback",
            feedback_training.problem->run(feedback.state.best->genes, 0), clip);
  const std::vector<double> random =
      initial_population(1, problem.gene_count(), defaults.init_range, defaults.init_sigma, 1)
          .front()
          .genes;
  const Tracking random_row = print_row("random network", problem.run(random, 0), clip);
  const ConstantBaseline constant = best_constant_activations(problem, 40, 16, threads);
  ConstantActivations constant_source(constant.activations);
  const Tracking constant_row =
      print_row("best constant activations", problem.run(constant_source, 0), clip);
  // Computed muscle control, and networks taught by it (train-controller --teacher with
  // threshold genes and state feedback), then fine-tuned by 32 generations from σ0 0.05.
  const std::vector<IkFrame> fit = fit_rig_to_capture(
      rig, clip, end_effector_chains(rig), "the clip", replay_base_poses(rig, clip, options.base));
  MuscleTracker tracker(
      rig, captured_coordinate_curves(rig, fit, *clip.frame_time, TrackerSettings().cutoff_hz),
      *clip.frame_time, options.drive.model, TrackerSettings());
  const Tracking tracker_row =
      print_row("computed muscle control (--track)", problem.run(tracker, 0), clip);
  ControllerDesign taught_design = feedback_design;
  taught_design.threshold_genes = true;
  Training taught_training = training_for(rig, {clip}, taught_design, options, threads);
  std::vector<Tracking> taught_rows;
  double taught_seconds = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    const Trained run = teach_and_tune(taught_training, seed, generations, threads, taught_seconds);
    const std::string name = "taught by the tracker, seed " + std::to_string(seed);
    taught_rows.push_back(
        print_row(name.c_str(), taught_training.problem->run(run.state.best->genes, 0), clip));
  }
  // The batch's network (samples/myohand): joint coordinates in, their accelerations out.
  ControllerDesign accelerations_design = taught_design;
  accelerations_design.input.state_feedback = false;
  accelerations_design.input.relative_window = true;
  accelerations_design.input.velocity_feedback = true;
  accelerations_design.input.kind = InputKind::JointCoordinates;
  accelerations_design.input.spacing = 1;
  accelerations_design.input.lead = 1;
  accelerations_design.hidden = {};
  accelerations_design.output = ControllerOutput::Accelerations;
  const TeacherSettings spread = batch_teacher();  // README's settings for it
  Training accelerations_training =
      training_for(rig, {clip}, accelerations_design, options, threads, false);
  double accelerations_seconds = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    const Trained run = teach_and_tune(accelerations_training, seed, generations, threads,
                                       accelerations_seconds, spread);
    const std::string name = "taught, coordinates, seed " + std::to_string(seed);
    print_row(name.c_str(), accelerations_training.problem->run(run.state.best->genes, 0), clip);
  }
  std::printf(
      "  (full CMA-ES took %.1f s, the state feedback run %.1f s, teaching and fine-tuning %.1f s "
      "per seed, with accelerations out %.1f s; the tracker's fingertip %.2f mm)\n",
      full_run.seconds, feedback.seconds, taught_seconds / 3, accelerations_seconds / 3,
      tracker_row.tip);
  const auto ratio = [&](double Tracking::*field, const Tracking& baseline) {
    std::vector<double> values;
    for (const Tracking& row : trained) values.push_back(baseline.*field / row.*field);
    return median(values);
  };
  std::printf("  baseline error / trained error (median over the seeds): ");
  for (const auto& [name, baseline] :
       {std::pair<const char*, Tracking>{"random", random_row}, {"constant", constant_row}}) {
    std::printf("%s: MCP %.1fx PIP %.1fx DIP %.1fx tip %.1fx pose %.1fx%s", name,
                ratio(&Tracking::mcp, baseline), ratio(&Tracking::pip, baseline),
                ratio(&Tracking::dip, baseline), ratio(&Tracking::tip, baseline),
                ratio(&Tracking::pose, baseline), name[0] == 'r' ? "; " : "\n");
  }

  // Generalisation: train on the frames up to the one nearest the first pose in the clip's
  // middle third (so that the test part starts from the rig's rest), test on the rest. The
  // inputs are standardised over the training part only.
  std::size_t split = clip.frames.size() / 2;
  double nearest = 1e300;
  for (std::size_t f = clip.frames.size() / 3; f < 2 * clip.frames.size() / 3; ++f) {
    const double d =
        chain_differential(clip.frames[f].chains[0], clip.frames[0].chains[0], design.input.space);
    if (d < nearest) nearest = d, split = f;
  }
  const Motion head = sample_motion(1, static_cast<long long>(split));
  const Motion tail = sample_motion(static_cast<long long>(split) + 1, 0);
  Training head_training = training_for(rig, {head}, design, options, threads);
  TrainingProblem& train_part = *head_training.problem;
  TrainingProblem test_part(rig, head_training.controller, {tail}, train_part.options(), threads);
  std::printf(
      "\ngeneralisation: trained (defaults) on frames 1-%zu, replayed on frames %zu-%zu (which "
      "starts %.3f rad "
      "from the rest pose)\n",
      split, split + 1, clip.frames.size(), nearest);
  print_header();
  std::vector<Tracking> seen, unseen;
  for (int seed = 1; seed <= 3; ++seed) {
    const Trained part = train(head_training, seeded(defaults, seed), generations, threads);
    const std::string seen_name = "trained part, seed " + std::to_string(seed);
    const std::string unseen_name = "unseen part, seed " + std::to_string(seed);
    seen.push_back(print_row(seen_name.c_str(), train_part.run(part.state.best->genes, 0), head));
    unseen.push_back(
        print_row(unseen_name.c_str(), test_part.run(part.state.best->genes, 0), tail));
  }
  std::printf("  unseen part:\n");
  print_spread(unseen);
  ConstantBaseline tail_constant = best_constant_activations(test_part, 40, 16, threads);
  ConstantActivations tail_constant_source(tail_constant.activations);
  print_row("unseen, best constant", test_part.run(tail_constant_source, 0), tail);
  print_row("unseen, random network", test_part.run(random, 0), tail);
  // Taught by the tracker on the training part (as above), reading the simulated pose itself
  // or the window relative to it with its velocity (train-controller --relative-window
  // --velocity-feedback), and the batch's network, joint coordinates in and accelerations out
  // (as on the whole clip): how each carries to the unseen part.
  ControllerDesign relative_design = taught_design;
  relative_design.input.state_feedback = false;
  relative_design.input.relative_window = true;
  relative_design.input.velocity_feedback = true;
  struct Taught {
    const char* inputs;
    ControllerDesign design;
    TeacherSettings teacher;
    bool standardize;
  };
  for (const Taught& taught :
       {Taught{"absolute", taught_design, {}, true}, Taught{"relative", relative_design, {}, true},
        Taught{"coordinates", accelerations_design, spread, false}}) {
    Training taught_head =
        training_for(rig, {head}, taught.design, options, threads, taught.standardize);
    TrainingProblem taught_test(rig, taught_head.controller, {tail}, taught_head.problem->options(),
                                threads);
    std::vector<Tracking> taught_unseen;
    double seconds = 0;
    const char* inputs = taught.inputs;
    for (int seed = 1; seed <= 3; ++seed) {
      const Trained run =
          teach_and_tune(taught_head, seed, generations, threads, seconds, taught.teacher);
      const std::string name =
          std::string("unseen, taught, ") + inputs + ", seed " + std::to_string(seed);
      taught_unseen.push_back(
          print_row(name.c_str(), taught_test.run(run.state.best->genes, 0), tail));
    }
    std::printf("  unseen part, taught (%s inputs; %.1f s per seed):\n", inputs, seconds / 3);
    print_spread(taught_unseen);
  }

  // Each default against its alternative: everything else at the defaults, seeds 1–3.
  struct Variant {
    const char* name;
    std::function<void(ControllerDesign&, TrainingOptions&, EvolutionSettings&, bool&)> change;
  };
  const Variant variants[] = {
      {"window frames adjacent (thesis)",
       [](auto& d, auto&, auto&, bool&) { d.input.spacing = 1; }},
      {"window frames 3 apart", [](auto& d, auto&, auto&, bool&) { d.input.spacing = 3; }},
      {"window frames 10 apart", [](auto& d, auto&, auto&, bool&) { d.input.spacing = 10; }},
      {"window ending 2 frames past t", [](auto& d, auto&, auto&, bool&) { d.input.lead = 2; }},
      {"inputs not standardised",
       [](auto&, auto&, auto&, bool& standardize) { standardize = false; }},
      {"the GA, from ±1 with step 0.5",
       [](auto&, auto&, auto& e, bool&) { e = EvolutionSettings(); }},
      {"straight tendons",
       [](auto&, auto& o, auto&, bool&) { o.drive.model = MuscleModel::Straight; }},
      {"thesis muscles, F 0.5 N, 16 steps",
       [](auto&, auto& o, auto&, bool&) {
         o.drive.model = MuscleModel::Thesis;
         o.drive.force = 0.5;
         o.physics.substeps = 16;
       }},
      {"4 physics steps per frame", [](auto&, auto& o, auto&, bool&) { o.physics.substeps = 4; }},
      {"end-effector term weighted 1",
       [](auto&, auto& o, auto&, bool&) { o.objective.weights.end_effector = 1; }},
      {"no variety term", [](auto&, auto& o, auto&, bool&) { o.objective.weights.variety = 0; }},
  };
  std::printf(
      "\neach default against its alternative (median of seeds 1-3, the rest at the defaults; the "
      "tracking table's rows for comparison)\n");
  print_header();
  print_tracking("defaults", median_row(trained));
  for (const Variant& variant : variants) {
    ControllerDesign d = design;
    TrainingOptions o = options;
    EvolutionSettings e = defaults;
    bool standardize = true;
    variant.change(d, o, e, standardize);
    Training changed = training_for(rig, {clip}, d, o, threads, standardize);
    std::vector<Tracking> rows;
    for (int seed = 1; seed <= 3; ++seed) {
      const Trained run = train(changed, seeded(e, seed), generations, threads);
      rows.push_back(tracking_of(changed.problem->run(run.state.best->genes, 0), clip));
    }
    print_tracking(variant.name, median_row(rows));
  }
  return 0;
}
