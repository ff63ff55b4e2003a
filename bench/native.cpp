// bench-native: MyoHand's own muscles (`--muscle-model native`), where `make realdata` has
// fetched the hand (else it says it skipped). Two figures, each against its baseline in the
// same run, interleaved, medians:
//  - simulate with the native model against MuJoCo alone stepping the same model (the rig's MJCF
//    export with its <muscle>s) with the same controls: what sinew's replay loop adds. On the
//    whole hand with the wrist muscle-driven (39 muscles, 23 joints) and on the index finger
//    (7 muscles), each muscle at excitation 0.2 + 0.1 sin over the frames;
//  - the tracker (computed muscle control on the model's muscles, then on the via-point model)
//    following a MyoDM clip, in simulated seconds per wall second (× real time), on the index
//    finger and the whole hand.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "app/simulate.h"
#include "bench/ratio.h"
#include "formats/mot.h"
#include "formats/rig_file.h"
#include "formats/text_file.h"
#include "formats/vec.h"
#include "lib/control/inverse_kinematics.h"
#include "lib/motion/rig_motion.h"
#include "lib/muscle/muscle_actuation.h"
#include "lib/physics/mujoco_import.h"
#include "lib/physics/mujoco_model.h"
#include "lib/rig/mjcf_rig.h"
#include "lib/simulation/base_motion.h"
#include "lib/simulation/replay.h"
#include "training_timing.h"

using namespace sinew;

namespace {

constexpr double kFrameRate = 50;  // MyoDM's
constexpr int kFrames = 501;       // 10 s
constexpr int kRepetitions = 7;

// Every muscle's excitation at frame f: 0.2 + 0.1 sin, each muscle a little out of phase.
double excitation(int muscle, int frame) { return 0.2 + 0.1 * std::sin(0.05 * frame + muscle); }

class Waves final : public ActivationSource {
 public:
  void activations(int frame, double, const std::vector<Eigen::Isometry3d>&,
                   Eigen::VectorXd& a) override {
    for (Eigen::Index m = 0; m < a.size(); ++m) a[m] = excitation(static_cast<int>(m), frame);
  }
};

struct Rigs {
  Rig hand, index;
};

Rigs myohand_rigs(const std::string& model) {
  const MjcfModel mjcf = load_mjcf_model(model);
  MjcfRigOptions options;
  options.hull.max_vertices = 64;
  options.root = "ulna";  // the wrist muscle-driven
  options.end_effectors = {{"distph2"}, {"distph3"}, {"distph4"}, {"distph5"}, {"distal_thumb"}};
  Rigs rigs{rig_from_mjcf(mjcf, options), {}};
  options.root.clear();
  options.fingers = {"distph2"};
  options.end_effectors = {{"distph2"}};
  rigs.index = rig_from_mjcf(mjcf, options);
  return rigs;
}

// `rig` replayed by sinew with the native model, and its export stepped in MuJoCo alone with the
// same controls: (sinew's seconds, MuJoCo's seconds), medians, the replay recording every frame
// as simulate's does.
std::pair<double, double> replay_against_mujoco(const Rig& rig, PhysicsOptions physics) {
  physics = physics_for_model(physics, MuscleModel::Native);
  MujocoModel model = load_world_model(rig, physics);  // the world's, site for site
  MujocoData data(mj_makeData(model.get()));
  std::vector<int> actuator;
  for (const Muscle& muscle : rig.muscles)
    actuator.push_back(mj_name2id(model.get(), mjOBJ_ACTUATOR, muscle.name.c_str()));
  // Each side's model made once, each run from the same state (the trainer's way).
  const std::unique_ptr<PhysicsWorld> world = make_physics_world(rig, physics);
  const WorldState start = world->save_state();
  MuscleDrive drive(rig, MuscleDriveSettings{});
  ReplayOptions options;
  options.frames = kFrames;
  options.model = MuscleModel::Native;
  std::vector<double> sinew_times, mujoco_times;
  for (int r = 0; r < kRepetitions; ++r) {
    sinew_times.push_back(bench::seconds_of([&] {
      world->restore_state(start);
      Waves waves;
      replay(*world, waves, drive, options);
    }));
    mujoco_times.push_back(bench::seconds_of([&] {
      mj_resetData(model.get(), data.get());
      for (int f = 0; f + 1 < kFrames; ++f) {
        for (std::size_t m = 0; m < actuator.size(); ++m)
          data->ctrl[actuator[m]] = excitation(static_cast<int>(m), f);
        for (int s = 0; s < physics.substeps; ++s) mj_step(model.get(), data.get());
      }
    }));
  }
  return {bench::median(sinew_times), bench::median(mujoco_times)};
}

// The tracker following `clip` (.mot) on `rig` (its end effectors' chains): simulate's wall
// seconds, of which the capture's fit onto the rig (inverse kinematics, every frame), medians,
// and the clip's length in seconds.
struct Tracked {
  double seconds, fit, clip;
  std::size_t frames;
};
Tracked track(const Rig& rig, const std::string& clip,
              const std::vector<std::vector<std::string>>& chains, BaseReference base,
              MuscleModel model) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "sinew-bench-native";
  std::filesystem::create_directories(folder);
  const std::string rig_path = (folder / "rig.rig").string(),
                    vec_path = (folder / "clip.vec").string();
  write_file_atomically(rig_path, format_rig(rig));
  MocapOptions options;
  options.chains = chains;
  const Motion motion = rig_motion_to_vectors(rig, read_mot_file(clip).table, options);
  write_file_atomically(vec_path, format_vec(motion, "m"));
  SimulateRequest request;
  request.rig = rig_path;
  request.motion = vec_path;
  request.track = true;
  request.drive.model = model;
  request.base = base;
  request.output = (folder / "replay.vec").string();
  std::vector<double> times, fits;
  for (int r = 0; r < kRepetitions; ++r) {
    times.push_back(bench::seconds_of([&] { simulate_rig(request); }));
    fits.push_back(bench::seconds_of([&] {
      fit_rig_to_capture(rig, motion, end_effector_chains(rig), vec_path,
                         replay_base_poses(rig, motion, base));
    }));
  }
  std::filesystem::remove_all(folder);
  return {bench::median(times), bench::median(fits),
          (motion.frames.size() - 1) * *motion.frame_time, motion.frames.size()};
}

}  // namespace

int main() {
  const char* env = std::getenv("SINEW_DATA");
  const std::string data = env ? env
                               : std::string(std::getenv("HOME") ? std::getenv("HOME") : "") +
                                     "/.cache/sinew/myosuite-2.12.2";
  const std::string model = data + "/myo_sim/hand/myohand.xml", clip = data + "/mot/phone_lift.mot";
  if (!std::filesystem::exists(model) || !std::filesystem::exists(clip)) {
    std::printf("skipped: no MyoHand data in %s (make realdata)\n", data.c_str());
    return 0;
  }
  const Rigs rigs = myohand_rigs(model);
  PhysicsOptions physics;
  physics.frame_rate = kFrameRate;
  std::printf(
      "MyoHand's own muscles (--muscle-model native), %g s at %g frames/s x %d steps, one "
      "thread, median of %d:\n",
      (kFrames - 1) / kFrameRate, kFrameRate, physics.substeps, kRepetitions);
  for (const auto& [name, rig] :
       {std::pair<const char*, const Rig&>{"whole hand, wrist driven", rigs.hand},
        std::pair<const char*, const Rig&>{"index finger", rigs.index}}) {
    const auto [sinew_s, mujoco_s] = replay_against_mujoco(rig, physics);
    std::printf("  %-26s %2zu muscles: simulate %.3f s, MuJoCo alone %.3f s: %.3fx\n", name,
                rig.muscles.size(), sinew_s, mujoco_s, sinew_s / mujoco_s);
    bench::print_ratio(std::string("simulate / MuJoCo, native muscles, MyoHand ") + name,
                       sinew_s / mujoco_s, "×",
                       "MuJoCo alone stepping the same model, same controls");
  }
  const std::vector<std::vector<std::string>> hand_chains = {
      {"secondmc", "mcp2", "pm2_flexion", "md2_flexion"},
      {"thirdmc", "mcp3", "pm3_flexion", "md3_flexion"},
      {"fourthmc", "mcp4", "pm4_flexion", "md4_flexion"},
      {"fifthmc", "mcp5", "pm5_flexion", "md5_flexion"},
      {"trapezium", "cmc", "mp_flexion", "ip_flexion"}};
  // The tracker on MyoHand's own muscles, then on the via-point model (the batch's default).
  for (const auto& [model, model_name] :
       {std::pair<MuscleModel, const char*>{MuscleModel::Native, "native"},
        std::pair<MuscleModel, const char*>{MuscleModel::ViaPoint, "via-point"}}) {
    const Tracked index =
        track(rigs.index, clip, {hand_chains.front()}, BaseReference::RigRest, model);
    const Tracked hand = track(rigs.hand, clip, hand_chains, BaseReference::Fixed, model);
    std::printf(
        "simulate --track%s on phone_lift (%.2f s): all of it (x real time); the capture's "
        "fit onto the rig; the rest, the tracked replay and its outputs (x real time):\n",
        model == MuscleModel::Native ? "" : " --muscle-model via-point", index.clip);
    for (const auto& [name, t] :
         {std::pair<const char*, Tracked>{"index finger", index},
          std::pair<const char*, Tracked>{"whole hand, wrist driven", hand}}) {
      std::printf("  %-26s %.3f s (%.0fx), fit %.3f s, the rest %.3f s (%.0fx)\n", name, t.seconds,
                  t.clip / t.seconds, t.fit, t.seconds - t.fit, t.clip / (t.seconds - t.fit));
      const std::string what = std::string(model_name) + " muscles, MyoHand " + name;
      bench::print_ratio("tracker (simulate --track), " + what, t.clip / t.seconds, "× real time",
                         "the clip's length (phone_lift)", name[0] == 'i' ? ">= 500" : ">= 100");
      bench::print_ratio("tracker frames per second, " + what,
                         static_cast<double>(t.frames) / t.seconds, "frames/s",
                         "the clip's own rate: 50 frames/s");
    }
  }
  return 0;
}
