#pragma once
// What the training benchmarks share: wall and CPU time, medians, train-controller's training
// timed, and the bare physics steps it is measured against.

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include <sys/resource.h>

#include "app/train.h"
#include "lib/evolution/evolution.h"
#include "lib/physics/physics_world.h"
#include "lib/training/teacher.h"

namespace sinew::bench {

inline double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU seconds this process has used, all threads together.
inline double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

struct Trained {
  EvolutionState state;
  double seconds = 0;
  double cpu = 0;
  long long evaluations = 0;
};

// train-controller's training (app/train.h), timed.
inline Trained train(Training& training, EvolutionSettings settings, int generations, int threads) {
  Evolution evolution(settings, training.problem->gene_count());
  ExitCriteria exit;
  exit.generations = generations;
  Trained result;
  const double cpu_start = cpu_seconds();
  result.seconds = seconds_of([&] {
    run_training(training, evolution, exit, threads,
                 [&](const EvolutionState&, const GenerationReport& report) {
                   result.evaluations += report.evaluations;
                 });
  });
  result.cpu = cpu_seconds() - cpu_start;
  result.state = evolution.state();
  return result;
}

inline EvolutionSettings seeded(EvolutionSettings settings, int seed) {
  settings.seed = static_cast<std::uint64_t>(seed);
  return settings;
}

// The teacher of README.md's worked example and of the MyoHand batch's TRAIN_OPTIONS
// (samples/myohand/Makefile): 6 DAgger rounds of 8 rollouts, noise 0.3, ridge 1e-4.
inline TeacherSettings batch_teacher() {
  TeacherSettings teacher;
  teacher.rounds = 6;
  teacher.rollouts = 8;
  teacher.noise = 0.3;
  teacher.fit.ridge = 1e-4;
  return teacher;
}

// train-controller --teacher with `seed`: taught by the tracker, then `generations` of the
// default evolution fine-tune it from σ0 0.05. Adds its wall time, teaching and evolution, to
// `seconds` (the returned run's own seconds are the evolution's).
inline Trained teach_and_tune(Training& training, int seed, int generations, int threads,
                              double& seconds, TeacherSettings teacher = {}) {
  teacher.seed = static_cast<std::uint64_t>(seed);
  EvolutionSettings fine = seeded(training_evolution_settings(), seed);
  fine.init_sigma = 0.05;
  Trained run;
  seconds += seconds_of([&] {
    fine.initial_genes = teach_controller(*training.problem, teacher).genes;
    run = train(training, fine, generations, threads);
  });
  return run;
}

// `steps` bare physics steps of the rig, shared among `threads` worlds as the evaluations are.
inline double bare_steps_seconds(const Rig& rig, const PhysicsOptions& options, long long steps,
                                 int threads) {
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

}  // namespace sinew::bench
