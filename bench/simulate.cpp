// bench-simulate: the forefinger sample simulated with all eight muscles active, against the
// same rig stepped by the physics backend alone, in one run: at rest, and moved through the
// same motion by the muscles' forces recorded beforehand. Muscles that move the finger make
// the backend itself work harder (a joint at its limit brings in the constraint solver), so
// the ratio to the second is the cost of the muscle model (and of the simulation loop around
// it), the ratio to the first the cost of a muscle-driven finger. The runs are interleaved,
// so that a machine busy with other work slows all of them alike; besides wall time, each
// run's CPU time is measured too, which other work on a shared machine disturbs less. Then the
// reach of each muscle model: the pose full activation of each movement group holds after 3 s, and
// how far any joint went past its limit on the way (the sample clip needs MCP 80°, PIP 100°,
// DIP 67°, abduction ±12°).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "bench/ratio.h"
#include "formats/bone_meshes.h"
#include "formats/end.h"
#include "formats/jnt.h"
#include "formats/mus.h"
#include "lib/geometry/bone_hull.h"
#include "lib/paths/side_sites.h"
#include "lib/rig/rig_builder.h"
#include "lib/simulation/replay.h"

using namespace sinew;

namespace {

std::string sample(const std::string& file) {
  return std::string(SINEW_SOURCE_DIR) + "/samples/forefinger/" + file;
}

// The sample rig as hull-gen and rig-import make it by default.
Rig forefinger() {
  std::vector<BoneHull> hulls =
      make_bone_hulls(read_bone_meshes(sample("forefinger.bdy"), std::nullopt), HullOptions());
  return build_rig(hulls, read_jnt_file(sample("forefinger.jnt")),
                   read_mus_file(sample("forefinger.mus")), read_end_file(sample("forefinger.end")),
                   RigBuildOptions{});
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
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
          cpu_now() - cpu_start};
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
  options.frames = static_cast<int>(seconds * world.options().rate()) + 1;
  options.model = model;
  const Replay replay = sinew::replay(world, source, drive, options);
  return {replay.joint_positions.back(), worst_limit_violation(world.rig(), replay)};
}

void print_reach(const Rig& rig) {
  const std::vector<std::string> flexors = {"muscleGrp_distalFLEX", "muscleGrp_interFLEX",
                                            "muscleGrp_proxiFLEX"};
  const std::vector<std::string> extensors = {"muscleGrp_distalEXT", "muscleGrp_interEXT",
                                              "muscleGrp_proxiEXT"};
  const double degrees = 180 / M_PI;
  std::printf(
      "\nreach: the pose each group holds at full activation after 3 s (degrees; extensors from "
      "the "
      "flexors' pose), at the default 8 steps per frame\n");
  std::printf("  %-30s %-10s %8s %8s %8s %8s %12s\n", "model", "muscles", "abd", "MCP", "PIP",
              "DIP", "past limit");
  struct Model {
    const char* name;
    MuscleModel model;
    double F;
  };
  // The thesis model's forces are about twenty times the via-point model's at one F.
  for (const Model& m : {Model{"via-point (default), F = 10 N", MuscleModel::ViaPoint, 10},
                         Model{"straight, F = 10 N", MuscleModel::Straight, 10},
                         Model{"wrapped, F = 10 N", MuscleModel::Wrapped, 10},
                         Model{"thesis, F = 0.5 N", MuscleModel::Thesis, 0.5},
                         Model{"thesis, F = 1 N", MuscleModel::Thesis, 1}}) {
    struct Group {
      const char* name;
      std::vector<std::string> muscles;
      bool from_flexed;
    };
    for (const Group& g : {Group{"flexors", flexors, false}, Group{"extensors", extensors, true},
                           Group{"abductor", {"muscleGrp_ABD"}, false},
                           Group{"adductor", {"muscleGrp_ADD"}, false}}) {
      const auto world = make_physics_world(rig, PhysicsOptions{});
      double worst = 0;
      if (g.from_flexed) worst = hold(*world, m.model, m.F, flexors, 3).second;
      const auto [q, violation] = hold(*world, m.model, m.F, g.muscles, 3);
      std::printf("  %-30s %-10s %8.1f %8.1f %8.1f %8.1f %12.2f\n", m.name, g.name, q[0] * degrees,
                  q[1] * degrees, q[2] * degrees, q[3] * degrees,
                  std::max(worst, violation) * degrees);
    }
  }
}

// F of every muscle: the rig's own (10 N), or 0.5 N for the thesis model, whose forces are
// about twenty times the via-point model's at one F.
std::optional<double> muscle_force(MuscleModel model) {
  return model == MuscleModel::Thesis ? std::optional<double>(0.5) : std::nullopt;
}

Eigen::VectorXd half_active_tensions(const Rig& rig, MuscleModel model) {
  MuscleDriveSettings settings;
  settings.force = muscle_force(model);
  const Eigen::VectorXd a =
      Eigen::VectorXd::Constant(static_cast<Eigen::Index>(rig.muscles.size()), 0.5);
  Eigen::VectorXd tension;
  MuscleDrive(rig, settings).tensions(a, 0, tension);
  return tension;
}

// The forces a replay of `model` applies at every physics step, all eight muscles half active
// from the world's state `start`: co-contraction, the flexors winning (abduction at its limit,
// MCP 64°, PIP 46°, DIP 19° after 20 s).
std::vector<std::vector<PointForce>> muscle_forces_per_step(PhysicsWorld& world,
                                                            const WorldState& start,
                                                            MuscleModel model, int steps) {
  world.restore_state(start);
  const Rig& rig = world.rig();
  const MusclePaths paths = model_muscle_paths(rig, model);
  const Eigen::VectorXd tension = half_active_tensions(rig, model);
  std::vector<std::vector<PointForce>> per_step(steps);
  std::vector<Eigen::Isometry3d> X_WB;
  for (std::vector<PointForce>& forces : per_step) {
    world.body_poses(X_WB);
    muscle_forces(paths, model, X_WB, tension, forces);
    world.apply_forces(forces);
    world.step();
  }
  return per_step;
}

}  // namespace

int main() {
  const Rig rig = forefinger();
  const PhysicsOptions physics;  // the defaults: 30 frames per second, 8 steps each
  const int frames = 601;        // 20 s
  const double simulated = (frames - 1) / physics.rate();
  const int steps = (frames - 1) * physics.substeps;
  const int repetitions = 15;

  // One world, started again from the same state for every run, as the trainer does.
  const auto world = make_physics_world(rig, physics);
  const WorldState start = world->save_state();
  auto with_muscles = [&](MuscleModel model) {
    return [&, model] {
      world->restore_state(start);
      ConstantActivations source(
          Eigen::VectorXd::Constant(static_cast<Eigen::Index>(rig.muscles.size()), 0.5));
      MuscleDriveSettings settings;
      settings.force = muscle_force(model);
      MuscleDrive drive(rig, settings);
      ReplayOptions options;
      options.frames = frames;
      options.model = model;
      replay(*world, source, drive, options);
    };
  };
  // The backend moved through the same motion by the same forces, recorded beforehand: what
  // the muscle model adds to the physics it drives.
  auto with_recorded_forces = [&](MuscleModel model) {
    auto recorded = std::make_shared<std::vector<std::vector<PointForce>>>(
        muscle_forces_per_step(*world, start, model, steps));
    return [&, recorded] {
      world->restore_state(start);
      for (const std::vector<PointForce>& forces : *recorded) {
        world->apply_forces(forces);
        world->step();
      }
    };
  };
  struct Run {
    const char* name;
    std::function<void()> work;
    int baseline;  // the run whose time it is compared with, −1: none
  };
  const Run runs[] = {
      {"backend alone, at rest",
       [&] {
         world->restore_state(start);
         for (int i = 0; i < steps; ++i) world->step();
       },
       -1},
      {"backend, via-point run's forces", with_recorded_forces(MuscleModel::ViaPoint), 0},
      {"via-point muscles, all 8 active", with_muscles(MuscleModel::ViaPoint), 1},
      {"backend, thesis run's forces", with_recorded_forces(MuscleModel::Thesis), 0},
      {"thesis muscles, all 8 active", with_muscles(MuscleModel::Thesis), 3},
      {"backend, wrapped run's forces", with_recorded_forces(MuscleModel::Wrapped), 0},
      {"wrapped muscles, all 8 active", with_muscles(MuscleModel::Wrapped), 5}};
  const int count = static_cast<int>(std::size(runs));
  std::vector<std::vector<double>> wall(count), cpu(count);
  for (int r = 0; r < repetitions; ++r) {
    for (int i = 0; i < count; ++i) {
      const Timing timing = seconds(runs[i].work);
      wall[i].push_back(timing.wall);
      cpu[i].push_back(timing.cpu);
    }
  }

  std::printf(
      "forefinger sample, %d muscles half active, %g s simulated at %g frames/s x %d steps (%.3g "
      "ms), one "
      "thread, median of %d:\n",
      static_cast<int>(rig.muscles.size()), simulated, physics.rate(), physics.substeps,
      1e3 * physics.time_step(), repetitions);
  std::printf("  %-34s %24s   %s\n", "", "simulated s per wall s",
              "cost against the run above it, wall (CPU)");
  std::printf("  %-34s %24s\n", "", "(per CPU s)");
  for (int i = 0; i < count; ++i) {
    std::printf("  %-34s %10.0f (%6.0f)", runs[i].name, simulated / median(wall[i]),
                simulated / median(cpu[i]));
    if (const int b = runs[i].baseline; b >= 0) {
      std::printf("      %+4.0f%% (%+4.0f%%) against %s",
                  100 * (median(wall[i]) / median(wall[b]) - 1),
                  100 * (median(cpu[i]) / median(cpu[b]) - 1), runs[b].name);
    }
    std::printf("\n");
  }
  std::printf(
      "  the muscle models against the backend at rest, wall (CPU): via-point %+.0f%% (%+.0f%%), "
      "thesis "
      "%+.0f%% (%+.0f%%)\n",
      100 * (median(wall[2]) / median(wall[0]) - 1), 100 * (median(cpu[2]) / median(cpu[0]) - 1),
      100 * (median(wall[4]) / median(wall[0]) - 1), 100 * (median(cpu[4]) / median(cpu[0]) - 1));
  // The table's ratios, one line each for scripts/bench: each model against the backend moved
  // by its own recorded forces (what the muscle model adds), then against the backend at rest.
  for (const auto& [run, name, target] :
       {std::tuple<int, const char*, const char*>{2, "via-point", "<= 1.1"},
        {4, "thesis", ""},
        {6, "wrapped", ""}}) {
    const int b = runs[run].baseline;
    bench::print_ratio(std::string("simulate / backend, ") + name + " muscles (sample forefinger)",
                       median(wall[run]) / median(wall[b]), "×",
                       std::string("the backend moved by the ") + name + " run's recorded forces",
                       target);
  }
  for (const auto& [run, name] : {std::pair<int, const char*>{2, "via-point"}, {4, "thesis"}}) {
    bench::print_ratio(std::string("simulate / backend at rest, ") + name + " muscles",
                       median(wall[run]) / median(wall[0]), "×", "the backend alone, at rest");
  }
  print_reach(rig);
  return 0;
}
