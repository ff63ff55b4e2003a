// bench-simulate: the forefinger sample simulated with all eight muscles active, against the
// same rig stepped by the physics backend alone, in one run. Their ratio is the cost of the
// muscle model (and of the simulation loop around it). The runs are interleaved, so that a
// machine busy with other work slows all of them alike; besides wall time, each run's CPU
// time is measured too, which other work on a shared machine disturbs less. Then the reach of
// each muscle model: the pose full activation of each movement group holds after 3 s, and
// how far any joint went past its limit on the way (the sample clip needs MCP 80°, PIP 100°,
// DIP 67°, abduction ±12°).

#include <algorithm>
#include <cmath>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "formats/bone_meshes.h"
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
  std::vector<BoneHull> hulls = make_bone_hulls(read_bone_meshes(sample("forefinger.bdy"), std::nullopt), HullOptions());
  return build_rig(hulls, read_jnt_file(sample("forefinger.jnt")), read_mus_file(sample("forefinger.mus")),
                   read_end_file(sample("forefinger.end")), RigBuildOptions{});
}

struct Timing {
  double wall = 0, cpu = 0;  // s
};

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Timing seconds(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_now();
  work();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), cpu_now() - cpu_start};
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// The joint coordinates after `seconds` of the muscles `active` at activation 1 with force F
// from the world's current state, and the worst limit violation on the way (rad).
std::pair<Eigen::VectorXd, double> hold(PhysicsWorld& world, MuscleModel model, double F,
                                        const std::vector<std::string>& active, double seconds) {
  std::vector<std::pair<std::string, double>> named;
  for (const std::string& muscle : active) named.push_back({muscle, 1.0});
  ConstantActivations source(world.rig(), named);
  MuscleDriveSettings settings;
  settings.force = F;
  MuscleDrive drive(world.rig(), settings);
  ReplayOptions options;
  options.frames = static_cast<int>(seconds * world.options().frame_rate) + 1;
  options.model = model;
  const Replay replay = sinew::replay(world, source, drive, options);
  return {replay.joint_positions.back(), worst_limit_violation(world.rig(), replay)};
}

void print_reach(const Rig& rig) {
  const std::vector<std::string> flexors = {"muscleGrp_distalFLEX", "muscleGrp_interFLEX", "muscleGrp_proxiFLEX"};
  const std::vector<std::string> extensors = {"muscleGrp_distalEXT", "muscleGrp_interEXT", "muscleGrp_proxiEXT"};
  const double degrees = 180 / M_PI;
  std::printf("\nreach: the pose each group holds at full activation after 3 s (degrees; extensors from the "
              "flexors' pose), at the default 8 steps per frame\n");
  std::printf("  %-30s %-10s %8s %8s %8s %8s %12s\n", "model", "muscles", "abd", "MCP", "PIP", "DIP", "past limit");
  struct Model {
    const char* name;
    MuscleModel model;
    double F;
  };
  // The thesis model's forces are about twenty times the via-point model's at one F.
  for (const Model& m : {Model{"via-point (default), F = 10 N", MuscleModel::ViaPoint, 10},
                         Model{"straight, F = 10 N", MuscleModel::Straight, 10},
                         Model{"thesis, F = 0.5 N", MuscleModel::Thesis, 0.5},
                         Model{"thesis, F = 1 N", MuscleModel::Thesis, 1}}) {
    struct Group {
      const char* name;
      std::vector<std::string> muscles;
      bool from_flexed;
    };
    for (const Group& g : {Group{"flexors", flexors, false}, Group{"extensors", extensors, true},
                           Group{"abductor", {"muscleGrp_ABD"}, false}, Group{"adductor", {"muscleGrp_ADD"}, false}}) {
      const auto world = make_physics_world(rig, PhysicsOptions{});
      double worst = 0;
      if (g.from_flexed) worst = hold(*world, m.model, m.F, flexors, 3).second;
      const auto [q, violation] = hold(*world, m.model, m.F, g.muscles, 3);
      std::printf("  %-30s %-10s %8.1f %8.1f %8.1f %8.1f %12.2f\n", m.name, g.name, q[0] * degrees, q[1] * degrees,
                  q[2] * degrees, q[3] * degrees, std::max(worst, violation) * degrees);
    }
  }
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
  std::vector<double> wall[3], cpu[3];
  for (int r = 0; r < repetitions; ++r) {
    for (int i = 0; i < 3; ++i) {
      const Timing timing = seconds(runs[i]);
      wall[i].push_back(timing.wall);
      cpu[i].push_back(timing.cpu);
    }
  }

  std::printf("forefinger sample, %d muscles, %g s simulated at %g frames/s x %d steps (%.3g ms), one thread, "
              "median of %d:\n",
              static_cast<int>(rig.muscles.size()), simulated, physics.frame_rate, physics.substeps,
              1e3 * physics.time_step(), repetitions);
  std::printf("                                  simulated s per wall s (per CPU s)   muscle cost, wall (CPU)\n");
  const char* names[3] = {"backend alone, no muscles:      ", "via-point muscles, all 8 active:",
                          "thesis muscles, all 8 active:   "};
  for (int i = 0; i < 3; ++i) {
    std::printf("  %s  %6.0f (%6.0f)", names[i], simulated / median(wall[i]), simulated / median(cpu[i]));
    if (i > 0) {
      std::printf("                 %+4.0f%% (%+4.0f%%)", 100 * (median(wall[i]) / median(wall[0]) - 1),
                  100 * (median(cpu[i]) / median(cpu[0]) - 1));
    }
    std::printf("\n");
  }
  print_reach(rig);
  return 0;
}
