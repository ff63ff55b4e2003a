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
      make_physics_world(rig, physics_for_model(settings.physics, settings.model));
  if (settings.start_positions.size() > 0) world->set_joint_positions(settings.start_positions);
  ReplayOptions options;
  options.frames = settings.frames;
  options.model = settings.model;
  options.base_poses = settings.base_poses;
  options.limits = settings.limits;
  options.object_start = settings.object_start;
  options.pushes = settings.pushes;
  options.on_frame = settings.on_frame;
  return replay(*world, source, drive, options);
}

}  // namespace sinew
