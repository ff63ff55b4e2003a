#pragma once
// The network taught by the tracker (docs/decisions/accelerations-network.md): the
// tracker's activations on each training clip are targets the controller's networks are
// fitted to (supervised, on the inputs the networks read at the states the tracker's replay
// visits); then, round after round, the student drives each clip while the tracker labels the
// states the student visits with the activations it would give there (for networks of
// acceleration outputs, the accelerations q̈* it asks there, controller.h), and the networks are
// refitted to every sample so far (DAgger: Ross, Gordon & Bagnell 2011). Evolution fine-tunes
// from the genes it returns (train-controller --teacher).

#include <string>
#include <vector>

#include "lib/control/muscle_tracker.h"
#include "lib/control/network_fit.h"
#include "lib/training/training_problem.h"

namespace sinew {

struct TeacherSettings {
  TrackerSettings tracker;
  int rounds = 3;  // DAgger rounds after the first fit
  // Per clip and DAgger round, how many times the student drives it, each time with Gaussian
  // noise of this standard deviation added to its activations (clamped to [0, 1]) so that the
  // states it visits, which the tracker labels, spread around its own path (DART: Laskey et
  // al. 2017); the first of them without noise.
  int rollouts = 1;
  double noise = 0;
  NetworkFitSettings fit;
  double init_range = 0.3;  // the first fit starts from genes uniform in ±this (seeded)
  std::uint64_t seed = 1;
};

// One fit of the teaching: the samples so far and the networks' loss on them.
struct TeachingRound {
  int samples = 0;
  double loss = 0;   // the mean over the networks of their fit's final loss
  int blown_up = 0;  // clips the student's replay blew up on (its samples up to there kept)
};

struct Teaching {
  std::vector<double> genes;          // the taught controller's chromosome
  std::vector<TeachingRound> rounds;  // the first fit, then each DAgger round
};

// Teaches the problem's controller (feed-forward networks: a recurrent one is an Error) on its
// clips, `chains` the rig's chains matched with the clips' (end_effector_chains). Deterministic,
// on worker 0 of the problem.
Teaching teach_controller(TrainingProblem& problem, const TeacherSettings& settings);

}  // namespace sinew
