// bench-simulate: the forefinger sample simulated with all eight muscles active, against the
// same rig stepped by the physics backend alone, in one run. Their ratio is the cost of the
// muscle model (and of the simulation loop around it). The runs are interleaved, so that a
// machine busy with other work slows all of them alike.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "formats/bdy.h"
#include "formats/end.h"
#include "formats/jnt.h"
#include "formats/mus.h"
#include "lib/geometry/bone_hull.h"
#include "lib/rig/rig_builder.h"
#include "lib/simulation/replay.h"

using namespace sinew;

namespace {

std::string sample(const std::string& file) { return std::string(SINEW_SOURCE_DIR) + "/samples/forefinger/" + file; }

// The sample rig as hull-gen and rig-import make it by default.
Rig forefinger() {
  std::vector<BoneHull> hulls;
  for (const BdyObject& object : read_bdy_file(sample("forefinger.bdy"))) {
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector3d& v : object.vertices) points.push_back(v * 0.01);
    hulls.push_back(make_bone_hull(object.name, points, 1900, object.source));
  }
  return build_rig(hulls, read_jnt_file(sample("forefinger.jnt")), read_mus_file(sample("forefinger.mus")),
                   read_end_file(sample("forefinger.end")), RigBuildOptions{});
}

double seconds(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main() {
  const Rig rig = forefinger();
  const PhysicsOptions physics;  // the defaults: 30 frames per second, 8 steps each
  const int frames = 601;        // 20 s
  const double simulated = (frames - 1) / physics.frame_rate;
  const int steps = (frames - 1) * physics.substeps;
  const int repetitions = 15;

  // One world, started again from the same state for every run, as the trainer does.
  const auto world = make_physics_world(rig, physics);
  const WorldState start = world->save_state();
  auto with_muscles = [&](MuscleModel model) {
    return [&, model] {
      world->restore_state(start);
      // All eight muscles at once, half active: co-contraction holds the finger near rest.
      ConstantActivations source(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(rig.muscles.size()), 0.5));
      MuscleDriveSettings settings;
      if (model == MuscleModel::Thesis) settings.force = 0.5;  // its forces are about 20 times the via-point model's
      MuscleDrive drive(rig, settings);
      ReplayOptions options;
      options.frames = frames;
      options.model = model;
      replay(*world, source, drive, options);
    };
  };
  const std::function<void()> runs[] = {
      [&] {
        world->restore_state(start);
        for (int i = 0; i < steps; ++i) world->step();
      },
      with_muscles(MuscleModel::ViaPoint), with_muscles(MuscleModel::Thesis)};
  std::vector<double> times[3];
  for (int r = 0; r < repetitions; ++r) {
    for (int i = 0; i < 3; ++i) times[i].push_back(seconds(runs[i]));
  }
  const double backend = median(times[0]), via_point = median(times[1]), thesis = median(times[2]);

  std::printf("forefinger sample, %d muscles, %g s simulated at %g frames/s x %d steps (%.3g ms), median of %d:\n",
              static_cast<int>(rig.muscles.size()), simulated, physics.frame_rate, physics.substeps,
              1e3 * physics.time_step(), repetitions);
  std::printf("  backend alone, no muscles:         %6.0f simulated s per wall s\n", simulated / backend);
  std::printf("  via-point muscles, all 8 active:   %6.0f simulated s per wall s   muscle cost %+4.0f%%\n",
              simulated / via_point, 100 * (via_point / backend - 1));
  std::printf("  thesis muscles, all 8 active:      %6.0f simulated s per wall s   muscle cost %+4.0f%%\n",
              simulated / thesis, 100 * (thesis / backend - 1));
  return 0;
}
