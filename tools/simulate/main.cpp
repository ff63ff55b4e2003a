// simulate: a rig driven by muscle activations (a table, constants, or a controller network
// replaying a motion) in the physics engine; the replay as vector chains, BVH, glTF, an activation
// table, an activation plot and the fingertip's path.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "formats/bvh.h"
#include "formats/gltf_replay.h"
#include "formats/joint_map.h"
#include "formats/mot.h"
#include "formats/net.h"
#include "formats/muscle_table.h"
#include "formats/option_text.h"
#include "formats/rig_file.h"
#include "formats/svg_plot.h"
#include "formats/text_file.h"
#include "formats/tip_path.h"
#include "formats/tracking_report.h"
#include "formats/vec.h"
#include "lib/control/capture_check.h"
#include "lib/control/start_pose.h"
#include "lib/motion/rig_motion.h"
#include "lib/simulation/base_motion.h"
#include "lib/simulation/replay_motion.h"
#include "lib/simulation/simulate.h"
#include "lib/training/tracking_error.h"
#include "tools/common/progress_bar.h"
#include "tools/common/tool_main.h"

namespace {

struct Args {
  std::string rig;
  std::string activations, motion;
  std::vector<std::string> networks;
  std::vector<std::string> activate;
  std::string output, bvh, gltf, activations_out, plot, tip_path;
  double duration = 0;
  double frame_rate = 0;
  int substeps = sinew::PhysicsOptions().substeps;
  std::string model = "via-point";
  double force = 0;
  std::vector<std::string> force_scales;
  std::string force_scale_curves;
  std::vector<std::string> disabled;
  double noise = 0;
  std::uint64_t seed = 1;
  bool no_gravity = false;
  bool collisions = false;
  double armature = sinew::PhysicsOptions().armature;
  std::string base = sinew::base_reference_name(sinew::BaseReference::FirstFrame);
  std::string start = sinew::start_pose_name(sinew::StartPose::Captured);
  std::string report;
  std::vector<std::string> chains;
  std::string unit = "m";
  bool quiet = false;
};

void Configure(CLI::App& app, Args& args) {
  app.add_option("rig", args.rig, "rig file (.rig, rig-import's output)")->required();
  CLI::Option_group* drive = app.add_option_group("Muscle drive", "what activates the muscles: exactly one of");
  drive->add_option("--activations", args.activations,
                    "activation table (.sto: time, then a <muscle>.activation column per muscle; "
                    "what --activations-out writes)");
  drive->add_option("--activate", args.activate, "NAME=a: a muscle held at activation a (repeatable)");
  drive->add_option("--network", args.networks,
                    "controller network (.net; needs --motion); repeatable: each file's chains follow those of the "
                    "files before it (five one-finger networks drive a five-chain motion's chains 0-4 in order), "
                    "its muscles by name");
  drive->require_option(1);
  app.add_option("--motion", args.motion,
                 "motion (.vec): its frames and frame time, and its base, which moves the rig's kinematic root");
  app.add_option("-o,--output", args.output, "replayed motion as vector chains (.vec) ('-': standard output)")->required();
  app.add_option("--report", args.report,
                 "also how closely the replay tracks --motion: per joint the RMS of its bend's difference (degrees), "
                 "the fingertip's RMS distance (mm)");
  app.add_option("--base", args.base, "how the motion's first chain moves the kinematic base: first-frame (it starts at rest and follows the capture's changes: a capture of another skeleton) or rig-rest (the capture is this rig's own, mocap-to-vectors --rig on its joint angles: the base goes where the capture has it)")
      ->check(CLI::IsMember({"first-frame", "rig-rest"}));
  app.add_option("--start", args.start, "where a replay of --motion starts: captured (at rest in the clip's first pose: the rig's joint angles whose chain points as the clip's first frame does) or rest (the rig's rest pose)")
      ->check(CLI::IsMember({"captured", "rest"}));
  app.add_option("--bvh", args.bvh, "also the replay on the rig's skeleton (.bvh, centimetres)");
  app.add_option("--gltf", args.gltf, "also the rig's hulls animated (.glb, for any glTF viewer)");
  app.add_option("--activations-out", args.activations_out, "also the activations per frame (.sto)");
  app.add_option("--plot", args.plot, "also an activation-time graph per muscle (.svg)");
  app.add_option("--tip-path", args.tip_path, "also every end effector's position per frame (.csv)");
  app.add_option("--duration", args.duration,
                 "seconds to simulate (default: the motion's length, else the table's last time, else 1)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--frame-rate", args.frame_rate, "frames per second (default: the motion's, else 30)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--substeps", args.substeps, "physics steps per frame")->check(CLI::PositiveNumber);
  app.add_option("--model", args.model,
                 "muscle model: via-point (tension along the path, equal and opposite, each tendon held at its rest "
                 "moment arm where it crosses a joint), straight (the same with straight segments only) or thesis "
                 "(eq. 4.12)")
      ->check(CLI::IsMember({"via-point", "straight", "thesis"}));
  app.add_option("--force", args.force, "force magnitude F of every muscle, N (default: each muscle's, from the rig)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--force-scale", args.force_scales, "NAME=K: scale one muscle's F by K (repeatable)");
  app.add_option("--force-scale-curves", args.force_scale_curves,
                 "table (.sto) of force scales over time, a <muscle> column per muscle scaled (retiming)");
  app.add_option("--disable", args.disabled, "a disconnected muscle: its activation is 0 (repeatable)");
  app.add_option("--noise", args.noise, "standard deviation of Gaussian noise on every activation, each frame")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", args.seed, "seed of the noise");
  app.add_flag("--no-gravity", args.no_gravity, "simulate without gravity");
  app.add_flag("--collisions", args.collisions, "let the bones of the finger collide (those not joined to each other)");
  app.add_flag("-q,--quiet", args.quiet, "no progress line on the terminal");
  app.add_option("--armature", args.armature, "inertia added to every joint coordinate, kg·m²")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--chain", args.chains,
                 "rig joints of one output chain, root first, comma-separated (repeatable; default: per end effector "
                 "the chain from its linkID joint to it)");
  app.add_option("--unit", args.unit, "length unit of the .vec written")->check(CLI::IsMember({"m", "cm", "mm"}));
}

std::vector<std::pair<std::string, double>> named_numbers(const std::vector<std::string>& texts, const std::string& option) {
  std::vector<std::pair<std::string, double>> named;
  for (const std::string& text : texts) {
    const sinew::NamedNumber number = sinew::parse_named_number(text, {option, 0});
    named.emplace_back(number.name, number.value);
  }
  return named;
}

// The controller of the --network files, merged in the order given. A file that does not say
// what its networks read and drive (the thesis's .net) is wired to the rig, alone only.
sinew::Controller read_controllers(const std::vector<std::string>& paths, const sinew::Rig& rig) {
  std::vector<sinew::Controller> controllers;
  std::vector<sinew::SourceLocation> sources;
  for (const std::string& path : paths) {
    sinew::NetFile net = sinew::read_net_file(path);
    if (!net.wired) {
      if (paths.size() > 1) {
        throw sinew::Error({path, 0}, "the file does not say which chains and muscles its networks drive (no "
                                      "<inputmodel>): it cannot be given with other --network files");
      }
      sinew::wire_controller(net.controller, rig);
    }
    controllers.push_back(std::move(net.controller));
    sources.push_back({path, 0});
  }
  return sinew::merge_controllers(controllers, sources);
}

int Run(const Args& args) {
  const sinew::Rig rig = sinew::read_rig_file(args.rig);
  if (!args.tip_path.empty() && rig.end_effectors.empty()) {
    throw sinew::Error({args.rig, 0}, "the rig has no end effector: no tip path to write");
  }

  sinew::Motion motion;
  if (!args.motion.empty()) {
    sinew::VecFile file = sinew::read_vec_file(args.motion);
    for (const std::string& warning : file.warnings) std::cerr << "simulate: " << warning << "\n";
    motion = std::move(file.motion);
  }
  sinew::SimulateSettings settings;
  settings.physics.frame_rate = args.frame_rate > 0 ? args.frame_rate : motion.frame_time ? 1 / *motion.frame_time : 30;
  settings.physics.substeps = args.substeps;
  settings.physics.gravity = !args.no_gravity;
  settings.physics.collisions = args.collisions;
  settings.physics.armature = args.armature;
  settings.model = *sinew::parse_muscle_model(args.model);
  if (args.force > 0) settings.drive.force = args.force;
  settings.drive.force_scales = named_numbers(args.force_scales, "--force-scale");
  settings.drive.force_scales_source = {"--force-scale", 0};
  settings.drive.force_scale_curves_source = {args.force_scale_curves, 0};
  settings.drive.disabled_source = {"--disable", 0};
  if (!args.force_scale_curves.empty()) {
    for (auto& [muscle, curve] : sinew::read_muscle_curves(args.force_scale_curves, rig, sinew::MuscleTableKind::ForceScale)) {
      settings.drive.force_scale_curves.emplace_back(rig.muscles[muscle].name, std::move(curve));
    }
  }
  settings.drive.disabled = args.disabled;
  settings.drive.noise = args.noise;
  settings.drive.seed = args.seed;

  std::unique_ptr<sinew::ActivationSource> source;
  double default_seconds = 1;
  if (!args.networks.empty()) {
    // The controller reads the captured clip frame by frame (train-controller's input model).
    if (motion.frames.empty()) throw sinew::Error({"--network", 0}, "a controller network replays a motion: give --motion CLIP.vec");
    source = std::make_unique<sinew::ControllerSource>(read_controllers(args.networks, rig), motion, rig);
  } else if (!args.activations.empty()) {
    auto table = std::make_unique<sinew::TableActivations>(
        static_cast<int>(rig.muscles.size()), sinew::read_muscle_curves(args.activations, rig, sinew::MuscleTableKind::Activation));
    default_seconds = table->end_time();
    source = std::move(table);
  } else {
    source = std::make_unique<sinew::ConstantActivations>(rig, named_numbers(args.activate, "--activate"),
                                                          sinew::SourceLocation{"--activate", 0});
  }
  const double rate = settings.physics.frame_rate;
  settings.frames = args.duration > 0       ? sinew::frames_for(args.duration, rate)
                    : !motion.frames.empty() ? static_cast<int>(motion.frames.size())
                                             : sinew::frames_for(default_seconds, rate);
  if (!motion.frames.empty()) {
    sinew::BaseReference base = sinew::BaseReference::FirstFrame;
    sinew::parse_base_reference(args.base, base);
    settings.base_poses = sinew::base_poses_from_motion(rig, motion, base);
    if (static_cast<int>(settings.base_poses.size()) < settings.frames) {
      throw sinew::Error({args.motion, 0}, "the motion has " + std::to_string(settings.base_poses.size()) +
                                               " frames, fewer than the " + std::to_string(settings.frames) + " asked for");
    }
    settings.base_poses.resize(settings.frames);
    sinew::StartPose start = sinew::StartPose::Captured;
    sinew::parse_start_pose(args.start, start);
    try {
      settings.start_positions = sinew::start_coordinates(rig, motion.frames.front(), start);
    } catch (const sinew::Error& e) {
      throw sinew::Error({args.motion, 0}, std::string(e.what()) + " (--start rest replays it from the rest pose)");
    }
    for (const std::string& warning : sinew::check_capture_on_rig(rig, motion, start, args.motion)) {
      std::cerr << "simulate: " << warning << "\n";
    }
  }

  // A progress line on a terminal, every simulated second of motion.
  sinew::ProgressBar progress(args.quiet);
  const int frames_per_second = std::max(1, static_cast<int>(rate));
  settings.on_frame = [&progress, frames_per_second](int frame, int frames) {
    if ((frame + 1) % frames_per_second == 0 || frame + 1 == frames) {
      progress.show("frame " + std::to_string(frame + 1) + "/" + std::to_string(frames));
    }
  };
  const sinew::Replay replay = sinew::simulate(rig, *source, settings);
  progress.finish();

  // Every output is made before any is written: a failure leaves none behind.
  std::vector<std::vector<std::string>> chains;
  for (const std::string& chain : args.chains) chains.push_back(sinew::parse_joint_list(chain, "--chain"));
  if (chains.empty()) chains = sinew::end_effector_chains(rig);
  std::vector<std::pair<std::string, std::string>> outputs;
  const sinew::Motion replayed = sinew::replay_vectors(rig, replay, chains, "--chain");
  outputs.emplace_back(args.output, sinew::format_vec(replayed, args.unit));
  if (!args.report.empty()) {
    if (motion.frames.size() != replayed.frames.size()) {
      throw sinew::Error({"--report", 0}, "the report compares the replay with --motion frame by frame: give --motion, "
                                          "and no --duration or --frame-rate that change its frames");
    }
    std::vector<std::vector<sinew::VectorChain>> simulated;
    for (const sinew::MotionFrame& frame : replayed.frames) simulated.push_back(frame.chains);
    std::vector<std::string> ends;
    for (const std::vector<std::string>& chain : chains) ends.push_back(sinew::chain_end_name(rig, chain));
    outputs.emplace_back(args.report, sinew::format_tracking_report(sinew::tracking_error(motion, simulated), chains, ends,
                                                                    static_cast<int>(replayed.frames.size()),
                                                                    std::filesystem::path(args.motion).filename().string()));
  }
  if (!args.bvh.empty()) outputs.emplace_back(args.bvh, sinew::format_bvh(sinew::replay_skeleton(rig, replay)));
  if (!args.gltf.empty()) {
    outputs.emplace_back(args.gltf, sinew::format_glb(sinew::rig_mesh_animation(rig, replay.times, replay.X_WB)));
  }
  if (!args.activations_out.empty()) {
    const sinew::CoordinateTable table =
        sinew::muscle_table(rig, replay.times, replay.activations, sinew::MuscleTableKind::Activation);
    outputs.emplace_back(args.activations_out, sinew::format_mot(table, rig.name + "_activations"));
  }
  if (!args.plot.empty()) {
    std::vector<std::string> names;
    for (const sinew::Muscle& muscle : rig.muscles) names.push_back(muscle.name);
    const sinew::TimePlot plot =
        sinew::plot_of_columns("Muscle activations of " + rig.name, names, replay.times, replay.activations);
    outputs.emplace_back(args.plot, sinew::format_svg_plot(plot));
  }
  if (!args.tip_path.empty()) {
    std::vector<std::string> names;
    for (const sinew::EndEffector& end : rig.end_effectors) names.push_back(end.name);
    outputs.emplace_back(args.tip_path, sinew::format_tip_path(replay.times, replay.tip_W, names));
  }
  for (const auto& [path, contents] : outputs) sinew::write_file_atomically(path, contents);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "simulate",
                               "Replay a rig driven by its muscles in the physics engine (MuJoCo).", Configure, Run);
}
