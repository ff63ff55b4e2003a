#include "lib/training/training_problem.h"

#include <cmath>

#include "lib/control/rig_chain.h"
#include "lib/core/error.h"
#include "lib/muscle/muscle_actuation.h"
#include "lib/simulation/base_motion.h"
#include "lib/training/tracking_error.h"

namespace sinew {

struct TrainingProblem::Worker {
  std::unique_ptr<PhysicsWorld> world;
  WorldState start;
  Controller controller;
  MuscleDrive drive;
};

EvolutionSettings training_evolution_settings() {
  EvolutionSettings settings;
  settings.optimizer = OptimizerKind::CmaEs;
  settings.cma_covariance = CmaCovariance::Diagonal;
  settings.init_range = 0.3;
  settings.init_sigma = 0.3;
  return settings;
}

PoseSpace supported_pose_space(const std::vector<Motion>& clips) {
  for (const Motion& clip : clips) {
    for (const MotionFrame& frame : clip.frames) {
      for (const VectorChain& chain : frame.chains) {
        if (!chain.R_WR) return PoseSpace::LocalRootVector;
      }
    }
  }
  return PoseSpace::LocalRootFrame;
}

std::vector<int> chain_vector_counts(const std::vector<Motion>& clips) {
  std::vector<int> counts;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    if (clips[c].frames.empty())
      throw Error("training clip " + std::to_string(c + 1) + " has no frames");
    std::vector<int> these;
    for (const VectorChain& chain : clips[c].frames.front().chains)
      these.push_back(static_cast<int>(chain.vectors.size()));
    if (c > 0 && these != counts) {
      throw Error("training clip " + std::to_string(c + 1) +
                  " has other chains than the first (chains and vectors differ)");
    }
    counts = these;
  }
  if (counts.empty()) throw Error("training needs at least one clip");
  return counts;
}

std::vector<std::vector<VectorChain>> simulated_chains(const Rig& rig, const Replay& replay) {
  const std::vector<RigChain> chains = rig_chains(rig);
  std::vector<std::vector<VectorChain>> out;
  out.reserve(replay.X_WB.size());
  for (const std::vector<Eigen::Isometry3d>& X_WB : replay.X_WB) {
    std::vector<VectorChain> frame;
    for (std::size_t c = 0; c < chains.size(); ++c)
      frame.push_back(rig_vector_chain(chains[c], X_WB, static_cast<int>(c)));
    out.push_back(std::move(frame));
  }
  return out;
}

namespace {

// The clips' common frame rate, or `fallback` where none says.
double clip_frame_rate(const std::vector<Motion>& clips, double fallback) {
  std::optional<double> frame_time;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    if (!clips[c].frame_time) continue;
    if (frame_time && std::abs(*frame_time - *clips[c].frame_time) > 1e-9 * *frame_time) {
      throw Error("training clip " + std::to_string(c + 1) + " has a frame time of " +
                  std::to_string(*clips[c].frame_time) + " s, the first " +
                  std::to_string(*frame_time) + " s: resample them to one frame rate");
    }
    frame_time = clips[c].frame_time;
  }
  return frame_time ? 1 / *frame_time : fallback;
}

}  // namespace

TrainingProblem::TrainingProblem(const Rig& rig, Controller controller, std::vector<Motion> clips,
                                 const TrainingOptions& options, int workers,
                                 std::vector<ControllerFeatures> features)
    : rig_(rig),
      controller_(std::move(controller)),
      clips_(std::move(clips)),
      options_(options),
      features_(std::move(features)) {
  if (clips_.empty()) throw Error("training needs at least one clip");
  if (workers < 1) throw Error("training needs at least one worker");
  if (!features_.empty() && features_.size() != clips_.size())
    throw Error("training: features for " + std::to_string(features_.size()) + " clips, " +
                std::to_string(clips_.size()) + " clips");
  const bool compute_features = features_.empty();
  options_.physics.frame_rate = clip_frame_rate(clips_, options.physics.rate());
  options_.physics = physics_for_model(options_.physics, options_.drive.model);
  for (const Motion& clip : clips_) {
    base_poses_.push_back(replay_base_poses(rig_, clip, options_.base));
    if (compute_features)
      features_.push_back(controller_features(controller_, clip, rig_, base_poses_.back()));
    objectives_.emplace_back(clip, options_.objective, 1 / options_.physics.rate());
    start_positions_.push_back(start_coordinates(rig_, clip.frames.front(), options_.start));
  }
  for (int w = 0; w < workers; ++w) {
    auto worker = std::make_unique<Worker>(Worker{make_physics_world(rig_, options_.physics),
                                                  {},
                                                  controller_,
                                                  MuscleDrive(rig_, options_.drive)});
    worker->start = worker->world->save_state();
    workers_.push_back(std::move(worker));
  }
}

TrainingProblem::~TrainingProblem() = default;

long long TrainingProblem::steps_per_evaluation() const {
  long long steps = 0;
  for (const Motion& clip : clips_)
    steps += static_cast<long long>(clip.frames.size() - 1) * options_.physics.substeps;
  return steps;
}

ClipOutcome TrainingProblem::run(ActivationSource& source, int c, int worker) {
  Worker& w = *workers_.at(worker);
  w.world->restore_state(w.start);
  if (start_positions_[c].size() > 0) w.world->set_joint_positions(start_positions_[c]);
  w.drive.restart_noise();
  ReplayOptions replay_options;
  replay_options.frames = static_cast<int>(clips_[c].frames.size());
  replay_options.model = options_.drive.model;
  replay_options.base_poses = base_poses_[c];
  ClipOutcome outcome;
  try {
    outcome.replay = replay(*w.world, source, w.drive, replay_options);
  } catch (const Error& e) {
    outcome.blew_up = true;
    outcome.failure = e.what();
    outcome.terms = objectives_[c].failure_terms();
    return outcome;
  }
  outcome.chains = simulated_chains(rig_, outcome.replay);
  outcome.terms = objectives_[c].terms(outcome.chains);
  outcome.terms.effort = mean_activation(outcome.replay.activations, 2);
  return outcome;
}

ClipOutcome TrainingProblem::run(const std::vector<double>& genes, int c, int worker) {
  Worker& w = *workers_.at(worker);
  w.controller.set_genes(genes);
  ControllerActivations source(w.controller, features_[c], rig_, options_.drive.model);
  return run(source, c, worker);
}

Evaluation TrainingProblem::combine(const std::function<ClipOutcome(int)>& run_clip) const {
  Evaluation evaluation;
  std::vector<double> terms(objective_term_names().size(), 0.0);
  double error = 0;
  for (int c = 0; c < clip_count(); ++c) {
    const ClipOutcome outcome = run_clip(c);
    if (outcome.blew_up && evaluation.failed_part < 0) {
      evaluation.failed_part = c;
      evaluation.failure = outcome.failure;
    }
    error += objectives_[c].error(outcome.terms);
    const std::vector<double> values = outcome.terms.values();
    for (std::size_t t = 0; t < terms.size(); ++t) terms[t] += values[t];
  }
  const double clips = static_cast<double>(clip_count());
  for (double& term : terms) term /= clips;
  evaluation.fitness = -error / clips;
  evaluation.terms = std::move(terms);
  return evaluation;
}

Evaluation TrainingProblem::evaluate(const std::vector<double>& genes, int worker) {
  return combine([&](int c) { return run(genes, c, worker); });
}

Evaluation TrainingProblem::evaluate_source(
    const std::function<std::unique_ptr<ActivationSource>(int)>& source_for, int worker) {
  return combine([&](int c) {
    std::unique_ptr<ActivationSource> source = source_for(c);
    return run(*source, c, worker);
  });
}

}  // namespace sinew
