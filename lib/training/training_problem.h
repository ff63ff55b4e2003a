#pragma once
// Training as an optimisation problem (§5.3): a chromosome is set into the controller's
// networks, the controller drives the rig's muscles over every training clip from rest in
// the clip's first pose or the rig's rest pose (options.start; a kinematic root moved by the
// clip's base, as simulate --motion moves it), and
// the objectives score the simulated motion against the captured one. Each
// worker thread has its own physics world, so evaluations run in parallel and give the same
// result on any worker.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib/control/controller.h"
#include "lib/control/start_pose.h"
#include "lib/evolution/evolution.h"
#include "lib/evolution/individual.h"
#include "lib/muscle/activation_source.h"
#include "lib/muscle/muscle_drive.h"
#include "lib/objectives/motion_objective.h"
#include "lib/physics/physics_world.h"
#include "lib/simulation/base_motion.h"
#include "lib/simulation/replay.h"

namespace sinew {

struct TrainingOptions {
  PhysicsOptions physics;  // its frame rate is the clips' (1 / frame time) where they give one
  BaseReference base =
      BaseReference::FirstFrame;          // how a clip's first chain moves a kinematic base
  StartPose start = StartPose::Captured;  // where each clip's replay starts
  MuscleDriveSettings drive;
  ObjectiveSettings objective;
};

// The evolution train-controller runs unless told otherwise: CMA-ES with a diagonal covariance
// (sep-CMA-ES), which on the sample clip trains the forefinger's 1050 weights closer than the
// thesis's GA (EvolutionSettings' own defaults, with which a .gao without sinew's block is read)
// and nearly as close as full CMA-ES without its 1050 × 1050 covariance (bench-train measures
// it; docs/decisions/training-defaults.md has the figures). The mean starts uniform in
// ±0.3 and the step size is 0.3: about √(3/fan-in) for the network's 27 and 30 inputs per
// neuron (LeCun's uniform initialisation), so that with standardised inputs
// (lib/control/input_scaling.h) every sigmoid starts in its graded range instead of at 0 or 1.
EvolutionSettings training_evolution_settings();

// One clip simulated: what the replay recorded (empty when it blew up), its vector chains
// frame by frame, and the objective's terms.
struct ClipOutcome {
  bool blew_up = false;
  std::string failure;  // the blow-up's message
  Replay replay;
  std::vector<std::vector<VectorChain>> chains;  // [frame][chain]
  ObjectiveTerms terms;
};

// The local frame the clips allow: root-frame where every chain of every frame carries its
// root frame (R_WR), else root-vector.
PoseSpace supported_pose_space(const std::vector<Motion>& clips);

// The vector count of each chain of the clips (at least one clip, each with a frame); clips
// whose chains differ are an Error.
std::vector<int> chain_vector_counts(const std::vector<Motion>& clips);

// The rig's simulated chains at every frame of `replay`.
std::vector<std::vector<VectorChain>> simulated_chains(const Rig& rig, const Replay& replay);

class TrainingProblem {
 public:
  // `controller` lays out the networks (its weights do not matter); `clips` are the
  // captured motions, each with the rig's chains (at least one clip). Clips of different
  // frame rates, or chains that do not fit the rig or the controller, are an Error. `features`:
  // the clips' controller_features for `controller`'s layout at their replay's base poses,
  // where the caller has them already (standardize_inputs); empty: computed here.
  TrainingProblem(const Rig& rig, Controller controller, std::vector<Motion> clips,
                  const TrainingOptions& options, int workers,
                  std::vector<ControllerFeatures> features = {});
  ~TrainingProblem();

  const Rig& rig() const { return rig_; }
  const Controller& controller() const { return controller_; }
  int gene_count() const { return controller_.gene_count(); }
  int clip_count() const { return static_cast<int>(clips_.size()); }
  const Motion& clip(int c) const { return clips_[c]; }
  const MotionObjective& objective(int c) const { return objectives_[c]; }
  // What the controller's networks read of clip `c` (controller_features).
  const ControllerFeatures& features(int c) const { return features_[c]; }
  // Where clip `c`'s replay holds the rig's root, frame by frame (replay_base_poses).
  const std::vector<Eigen::Isometry3d>& base_poses(int c) const { return base_poses_[c]; }
  const TrainingOptions& options() const { return options_; }
  // Physics steps one evaluation takes (every clip's frames − 1, times the substeps).
  long long steps_per_evaluation() const;

  // The fitness of a chromosome: −(mean over clips of the objective's error E), with the
  // terms averaged over the clips; a clip that blew up counts the objective's failure terms
  // and is named in the evaluation's failed_part (its message in failure). Safe to call from
  // several threads at once with different workers (0 ≤ worker < workers).
  Evaluation evaluate(const std::vector<double>& genes, int worker);

  // Clip `c` driven by `genes` through the controller, or by any activation source.
  ClipOutcome run(const std::vector<double>& genes, int c, int worker = 0);
  ClipOutcome run(ActivationSource& source, int c, int worker = 0);
  // The fitness of activations from `source_for(c)` on every clip (the constant baseline).
  Evaluation evaluate_source(
      const std::function<std::unique_ptr<ActivationSource>(int)>& source_for, int worker);

 private:
  struct Worker;
  // The evaluation of every clip's outcome, `run_clip(c)`: its failed_part the first clip that
  // blew up.
  Evaluation combine(const std::function<ClipOutcome(int)>& run_clip) const;

  Rig rig_;
  Controller controller_;
  std::vector<Motion> clips_;
  TrainingOptions options_;
  std::vector<ControllerFeatures> features_;
  std::vector<MotionObjective> objectives_;
  std::vector<std::vector<Eigen::Isometry3d>>
      base_poses_;  // [clip][frame], as simulate --motion moves the base
  std::vector<Eigen::VectorXd> start_positions_;  // [clip] joint coordinates; empty: the rest pose
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace sinew
