// bench-train: train-controller's thesis configuration (population 50, 30 hidden neurons,
// 32 generations; §6.4: 6–7 hours in 2012) on the 308-frame sample clip. Prints the wall time,
// evaluations per second and, timed in the same run, the same number of bare physics steps;
// then how well the replays track the clip for the trained controllers (GA, CMA-ES), a random
// one and the best constant activations; then generalisation: trained on part of the clip,
// replayed on the rest.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>

#include "formats/motion_input.h"
#include "lib/evolution/evolution.h"
#include "lib/training/constant_baseline.h"
#include "lib/training/tracking_error.h"
#include "lib/training/training_problem.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;

namespace {

double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU seconds this process has used, all threads together.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// The sample motion's frames first..last (1-based; 0: the ends).
Motion sample_motion(long long first = 0, long long last = 0) {
  MotionConversion conversion;
  conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  if (first > 0) conversion.options.first_frame = first;
  if (last > 0) conversion.options.last_frame = last;
  return read_motion_as_vectors(test::sample_path("forefinger.bvh"), conversion).motion;
}

struct Trained {
  EvolutionState state;
  double seconds = 0;
  double cpu = 0;
  long long evaluations = 0;
};

Trained train(TrainingProblem& problem, EvolutionSettings settings, int generations, int threads) {
  Evolution evolution(settings, problem.gene_count());
  ExitCriteria exit;
  exit.generations = generations;
  Trained result;
  const double cpu_start = cpu_seconds();
  result.seconds = seconds_of([&] {
    evolution.run(exit, [&](const std::vector<double>& genes, int worker) { return problem.evaluate(genes, worker); },
                  threads, [&](const EvolutionState&, const GenerationReport& report) { result.evaluations += report.evaluations; });
  });
  result.cpu = cpu_seconds() - cpu_start;
  result.state = evolution.state();
  return result;
}

// `steps` bare physics steps of the rig, shared among `threads` worlds as the evaluations are.
double bare_steps_seconds(const Rig& rig, const PhysicsOptions& options, long long steps, int threads) {
  std::vector<std::unique_ptr<PhysicsWorld>> worlds;
  for (int t = 0; t < threads; ++t) worlds.push_back(make_physics_world(rig, options));
  return seconds_of([&] {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        for (long long s = t; s < steps; s += threads) worlds[t]->step();
      });
    }
    for (std::thread& thread : pool) thread.join();
  });
}

void print_row(const char* name, const ClipOutcome& outcome, const Motion& clip) {
  if (outcome.blew_up) {
    std::printf("  %-28s blew up: %s\n", name, outcome.failure.c_str());
    return;
  }
  const TrackingError error = tracking_error(clip, outcome.chains);
  std::printf("  %-28s %7.1f %7.1f %7.1f %9.1f %9.3f\n", name, error.joint_rms_degrees[0], error.joint_rms_degrees[1],
              error.joint_rms_degrees[2], error.fingertip_rms_mm, outcome.terms.pose);
}

void print_header() {
  std::printf("  %-28s %7s %7s %7s %9s %9s\n", "controller", "MCP °", "PIP °", "DIP °", "tip mm", "pose rad");
}

}  // namespace

int main() {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const int threads = thread_count(0);
  const Rig rig = test::forefinger_rig();
  const Motion clip = sample_motion();
  const ControllerDesign design;
  const TrainingOptions options;
  const Controller controller = design_controller(rig, {4}, design);
  TrainingProblem problem(rig, controller, {clip}, options, threads);
  const int generations = 32;
  std::printf("train-controller, thesis configuration: population 50, 30 hidden, %d generations, %zu frames, "
              "%d physics steps per frame, %d threads\n",
              generations, clip.frames.size(), options.physics.substeps, threads);

  // Speed: the GA with seeds 1, 2, 3, and the same number of bare steps after each.
  std::vector<double> wall, cpu, bare, bare_cpu;
  std::vector<Trained> ga_runs;
  for (int seed = 1; seed <= 3; ++seed) {
    EvolutionSettings settings;
    settings.seed = static_cast<std::uint64_t>(seed);
    ga_runs.push_back(train(problem, settings, generations, threads));
    const Trained& ga = ga_runs.back();
    wall.push_back(ga.seconds);
    cpu.push_back(ga.cpu);
    const double cpu_start = cpu_seconds();
    bare.push_back(bare_steps_seconds(rig, problem.options().physics, ga.evaluations * problem.steps_per_evaluation(), threads));
    bare_cpu.push_back(cpu_seconds() - cpu_start);
  }
  const Trained& ga = ga_runs.front();
  const double steps = static_cast<double>(ga.evaluations * problem.steps_per_evaluation());
  std::printf("\nspeed (median of 3 runs, seeds 1-3)\n");
  std::printf("  training wall time      %8.2f s   (the thesis: 6-7 hours; target: < 15 s)\n", median(wall));
  std::printf("  training CPU time       %8.2f s   all threads together (the machine is shared: wall time includes waiting)\n",
              median(cpu));
  std::printf("  evaluations             %8lld     %.0f per second\n", ga.evaluations, ga.evaluations / median(wall));
  std::printf("  bare physics steps      %8.2f s   for the same %.0f steps (%.0f per second); training / bare = %.2f\n",
              median(bare), steps, steps / median(bare), median(wall) / median(bare));
  std::printf("  bare steps CPU time     %8.2f s   training CPU / bare CPU = %.2f\n", median(bare_cpu),
              median(cpu) / median(bare_cpu));

  // Quality on the whole clip.
  EvolutionSettings cma_full;
  cma_full.optimizer = OptimizerKind::CmaEs;
  cma_full.init_sigma = 1;
  EvolutionSettings cma_diagonal = cma_full;
  cma_diagonal.cma_covariance = CmaCovariance::Diagonal;
  const Trained full = train(problem, cma_full, generations, threads);
  const Trained diagonal = train(problem, cma_diagonal, generations, threads);
  ControllerDesign feedback_design = design;
  feedback_design.input.state_feedback = true;
  TrainingProblem feedback_problem(rig, design_controller(rig, {4}, feedback_design), {clip}, options, threads);
  const Trained feedback = train(feedback_problem, EvolutionSettings(), generations, threads);
  const ConstantBaseline constant = best_constant_activations(problem, 40, 16, 1, threads);
  ConstantActivations constant_source(constant.activations);
  const std::vector<double> random = initial_population(1, problem.gene_count(), EvolutionSettings().init_range,
                                                        EvolutionSettings().init_sigma, 1).front().genes;
  std::printf("\ntracking the %zu-frame clip (RMS over frames; joint: the bend between the two bones)\n", clip.frames.size());
  print_header();
  for (std::size_t r = 0; r < ga_runs.size(); ++r) {
    print_row(("trained, GA, seed " + std::to_string(r + 1)).c_str(), problem.run(ga_runs[r].state.best->genes, 0), clip);
  }
  print_row("trained, CMA-ES (full)", problem.run(full.state.best->genes, 0), clip);
  print_row("trained, CMA-ES (diagonal)", problem.run(diagonal.state.best->genes, 0), clip);
  print_row("trained, GA, state feedback", feedback_problem.run(feedback.state.best->genes, 0), clip);
  print_row("random network", problem.run(random, 0), clip);
  print_row("best constant activations", problem.run(constant_source, 0), clip);
  std::printf("  (CMA-ES runs took %.1f s (full) and %.1f s (diagonal))\n", full.seconds, diagonal.seconds);

  // Generalisation: train on the frames up to the one nearest the first pose in the clip's
  // middle third (so that the test part starts from the rig's rest), test on the rest.
  std::size_t split = clip.frames.size() / 2;
  double nearest = 1e300;
  for (std::size_t f = clip.frames.size() / 3; f < 2 * clip.frames.size() / 3; ++f) {
    const double d = chain_differential(clip.frames[f].chains[0], clip.frames[0].chains[0], design.input.space);
    if (d < nearest) nearest = d, split = f;
  }
  const Motion head = sample_motion(1, static_cast<long long>(split));
  const Motion tail = sample_motion(static_cast<long long>(split) + 1, 0);
  TrainingProblem train_part(rig, controller, {head}, options, threads);
  TrainingProblem test_part(rig, controller, {tail}, options, threads);
  const Trained part = train(train_part, EvolutionSettings(), generations, threads);
  ConstantBaseline tail_constant = best_constant_activations(test_part, 40, 16, 1, threads);
  ConstantActivations tail_constant_source(tail_constant.activations);
  std::printf("\ngeneralisation: GA trained on frames 1-%zu, replayed on frames %zu-%zu (which starts %.3f rad from the rest pose)\n",
              split, split + 1, clip.frames.size(), nearest);
  print_header();
  print_row("trained part (frames 1-)", train_part.run(part.state.best->genes, 0), head);
  print_row("unseen part", test_part.run(part.state.best->genes, 0), tail);
  print_row("unseen, best constant", test_part.run(tail_constant_source, 0), tail);
  print_row("unseen, random network", test_part.run(random, 0), tail);
  return 0;
}
