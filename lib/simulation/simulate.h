#pragma once
// simulate as a library call: a rig, what drives its muscles, and the settings, in; the
// replay out.

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "lib/simulation/replay.h"

namespace sinew {

struct SimulateSettings {
  PhysicsOptions physics;
  MuscleDriveSettings drive;  // its muscle model too
  int frames = 31;            // 1 s at 30 frames per second
  // The kinematic root's pose per frame (base_poses_from_motion); empty: it stays at rest.
  std::vector<Eigen::Isometry3d> base_poses;
  // The joint coordinates it starts at (joint_coordinates order), at rest; empty: the rest pose.
  Eigen::VectorXd start_positions;
  BlowUpLimits limits;
  // The object's start and the pushes (ReplayOptions'), and its mass and inertia scaled by
  // `object_mass_scale` (> 0).
  std::optional<Eigen::Isometry3d> object_start;
  std::vector<Push> pushes;
  double object_mass_scale = 1;
  // ReplayOptions::held_joints (simulate --hold-capture); empty: none.
  std::function<void(double elapsed, Eigen::VectorXd& q, Eigen::VectorXd& v)> held_joints;
  std::function<void(int frame, int frames)> on_frame;  // ReplayOptions::on_frame
};

// The frames of a replay `seconds` long at `frame_rate`: the start, then one per frame time.
// More than kMaxFrames (lib/motion/frame_limit.h) is an Error.
int frames_for(double seconds, double frame_rate);

// The most physics steps one replay takes: a billion, about half an hour of a finger on one core
// (bench-simulate), so that a substep count typed wrong is an error at once.
constexpr double kMaxPhysicsSteps = 1e9;
// An Error where `frames` frames of `substeps` steps each are more than kMaxPhysicsSteps.
void check_physics_steps(int frames, int substeps);

// The most memory one replay's record may take (Replay, and the outputs made from it): 8 GiB.
constexpr double kMaxReplayBytes = 8.0 * (1u << 30);
// About how many bytes `frames` frames of a replay of `rig` take at its peak: its record (every
// body's pose, the joint coordinates, the tips, the activations and tensions, the object) and
// the outputs made from it.
double replay_bytes(const Rig& rig, int frames);
// An Error where replay_bytes is more than kMaxReplayBytes, saying how many frames would do.
void check_replay_memory(const Rig& rig, int frames);

// The rig from its start pose (settings.start_positions, else the rest pose), at rest, driven
// by `source` through the muscle drive.
Replay simulate(const Rig& rig, ActivationSource& source, const SimulateSettings& settings);

}  // namespace sinew
