#include "lib/simulation/simulate.h"

#include <cmath>
#include <cstdio>

#include "lib/motion/frame_limit.h"
#include "lib/muscle/muscle_actuation.h"

namespace sinew {

int frames_for(double seconds, double frame_rate) {
  if (!(seconds >= 0) || !(frame_rate > 0))
    throw Error("a duration needs a non-negative length and a positive frame rate");
  const double frames = std::round(seconds * frame_rate) + 1;
  check_frame_count(frames, seconds, frame_rate);
  return static_cast<int>(frames);
}

void check_physics_steps(int frames, int substeps) {
  const double steps = static_cast<double>(frames - 1) * substeps;
  if (steps <= kMaxPhysicsSteps) return;
  char text[200];
  std::snprintf(text, sizeof text,
                "%d frames of %d substeps are %.3g physics steps, more than the %.0e a replay may "
                "take (fewer substeps, a lower frame rate or a shorter duration)",
                frames, substeps, steps, kMaxPhysicsSteps);
  throw Error(text);
}

double replay_bytes(const Rig& rig, int frames) {
  // Five times the record itself: the chains, the text and its growth made from it (the
  // forefinger's 90,001 frames, `simulate --duration 3000 -o out.vec`, took 460 MB at its peak,
  // 5.1 kB a frame, against a record of 1.07 kB).
  const double per_frame =
      5 * (sizeof(Eigen::Isometry3d) * (rig.bodies.size() + (rig.object ? 1 : 0)) +
           sizeof(double) * (static_cast<double>(joint_coordinates(rig).size()) +
                             3.0 * static_cast<double>(rig.end_effectors.size()) +
                             2.0 * static_cast<double>(rig.muscles.size()) + 1) +
           6 * 32);  // the frame's vectors' own heads and allocations
  return per_frame * frames;
}

void check_replay_memory(const Rig& rig, int frames) {
  const double bytes = replay_bytes(rig, frames);
  if (bytes <= kMaxReplayBytes) return;
  char text[300];
  std::snprintf(
      text, sizeof text,
      "%d frames of rig '%s' would take about %.1f GiB of memory to replay, more than the "
      "%.0f GiB a replay may (at most %.0f frames: a shorter duration or a lower frame "
      "rate)",
      frames, rig.name.c_str(), bytes / (1u << 30), kMaxReplayBytes / (1u << 30),
      std::floor(kMaxReplayBytes / (bytes / frames)));
  throw Error(text);
}

Replay simulate(const Rig& given, ActivationSource& source, const SimulateSettings& settings) {
  if (!(settings.object_mass_scale > 0 && std::isfinite(settings.object_mass_scale)))
    throw Error("the object's mass scale must be positive and finite");
  Rig rig = given;
  if (rig.object) {
    rig.object->mass.mass *= settings.object_mass_scale;
    rig.object->mass.inertia *= settings.object_mass_scale;
  }
  MuscleDrive drive(rig, settings.drive);
  const std::unique_ptr<PhysicsWorld> world =
      make_physics_world(rig, physics_for_model(settings.physics, settings.drive.model));
  if (settings.start_positions.size() > 0) world->set_joint_positions(settings.start_positions);
  ReplayOptions options;
  options.frames = settings.frames;
  options.model = settings.drive.model;
  options.base_poses = settings.base_poses;
  options.limits = settings.limits;
  options.object_start = settings.object_start;
  options.pushes = settings.pushes;
  options.held_joints = settings.held_joints;
  options.on_frame = settings.on_frame;
  return replay(*world, source, drive, options);
}

}  // namespace sinew
