#include "app/simulate.h"

#include <cmath>
#include <filesystem>
#include <memory>

#include "app/grasp.h"
#include "app/source_errors.h"
#include "app/tracking_plot.h"
#include "formats/bvh.h"
#include "formats/gltf_replay.h"
#include "formats/mot.h"
#include "formats/muscle_table.h"
#include "formats/net.h"
#include "formats/numbers.h"
#include "formats/rig_file.h"
#include "formats/svg_plot.h"
#include "formats/tip_path.h"
#include "formats/tracking_report.h"
#include "formats/vec.h"
#include "lib/control/capture_check.h"
#include "lib/control/controller.h"
#include "lib/core/frame_rate.h"
#include "lib/motion/rig_motion.h"
#include "lib/muscle/activation_source.h"
#include "lib/muscle/muscle_actuation.h"
#include "lib/simulation/base_motion.h"
#include "lib/simulation/replay_motion.h"
#include "lib/simulation/simulate.h"
#include "lib/training/tracking_error.h"

namespace sinew {
namespace {

// The controller of the network files, merged in the order given. A file that does not say
// what its networks read and drive (the thesis's .net) is wired to the rig, alone only.
Controller read_controllers(const std::vector<std::string>& paths, const Rig& rig) {
  std::vector<Controller> controllers;
  std::vector<SourceLocation> sources;
  for (const std::string& path : paths) {
    NetFile net = read_net_file(path);
    if (!net.wired) {
      if (paths.size() > 1) {
        throw Error({path, 0},
                    "the file does not say which chains and muscles its networks drive (no "
                    "<inputmodel>): it cannot be given with other --network files");
      }
      with_source(path, [&] { wire_controller(net.controller, rig); });
    }
    controllers.push_back(std::move(net.controller));
    sources.push_back({path, 0});
  }
  return merge_controllers(controllers, sources);
}

// A network's activations, checked where they come from: one that is not a number or lies
// outside [0, 1] is the network's (its weights or what they make of the inputs overflow), named
// so, where the replay's own check would name the rig.
class CheckedNetworkSource final : public ActivationSource {
 public:
  CheckedNetworkSource(std::unique_ptr<ActivationSource> network, const Rig& rig,
                       std::string origin)
      : network_(std::move(network)), rig_(rig), origin_(std::move(origin)) {}
  void start(PhysicsWorld& world, const MuscleDrive& drive) override {
    network_->start(world, drive);
  }
  void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                   Eigen::VectorXd& a) override {
    network_->activations(frame, time, X_WB, a);
    for (Eigen::Index m = 0; m < a.size(); ++m) {
      if (a[m] >= 0 && a[m] <= 1) continue;
      const std::string value = std::isnan(a[m])
                                    ? std::string("an activation that is not a number")
                                    : "the activation " + format_double(a[m]) + ", outside [0, 1]";
      throw Error({origin_, 0}, "frame " + std::to_string(frame + 1) +
                                    ": the network gives muscle " +
                                    rig_.muscles[static_cast<std::size_t>(m)].name + " " + value +
                                    ": its weights, or what they make of the inputs, overflow");
    }
  }

 private:
  std::unique_ptr<ActivationSource> network_;
  const Rig& rig_;
  std::string origin_;
};

// An excitation table for the native model drives every muscle of the model: a muscle without a
// column is an Error at the table's labels (the first missing).
void check_every_muscle(const Rig& rig, const CoordinateTable& table,
                        const std::vector<std::pair<int, TimeCurve>>& curves) {
  std::vector<bool> given(rig.muscles.size(), false);
  for (const auto& [muscle, curve] : curves) given[static_cast<std::size_t>(muscle)] = true;
  for (std::size_t m = 0; m < given.size(); ++m) {
    if (!given[m])
      throw Error({table.source, table.label_line},
                  "no column for muscle " + rig.muscles[m].name +
                      ": the native muscle model drives every actuator of the model");
  }
}

// What drives the muscles, and how long it lasts where no motion says.
// `fit`: the motion fitted onto the rig (fit_rig_to_capture), its root where the replay holds
// it: what the tracker follows.
// `root_poses`: where the replay holds the rig's root (replay_base_poses).
// `object_poses`: the captured object's, where the replay holds one.
std::unique_ptr<ActivationSource> activation_source(
    const SimulateRequest& request, const Rig& rig, const Motion& motion,
    const std::vector<IkFrame>& fit, const std::vector<Eigen::Isometry3d>& root_poses,
    const std::vector<Eigen::Isometry3d>& object_poses, double& default_seconds) {
  default_seconds = 1;
  if (request.track) {
    if (motion.frames.size() < 2)
      throw Error({"--track", 0}, "the tracker follows a motion: give --motion CLIP.vec");
    const double frame_time = frame_time_or_default(motion.frame_time);
    auto tracker = std::make_unique<MuscleTracker>(
        rig, captured_coordinate_curves(rig, fit, frame_time, request.tracker.cutoff_hz),
        frame_time, request.drive.model, request.tracker);
    if (!object_poses.empty()) {
      std::vector<Eigen::Vector3d> path;
      for (const Eigen::Isometry3d& X_WO : object_poses) path.push_back(X_WO.translation());
      tracker->follow_object(path);
    }
    return tracker;
  }
  if (request.hold_capture) {
    if (motion.frames.size() < 2)
      throw Error({"--hold-capture", 0}, "the held capture is a motion's: give --motion CLIP.vec");
    return std::make_unique<ConstantActivations>(
        Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rig.muscles.size())));
  }
  if (!request.networks.empty()) {
    if (motion.frames.empty())
      throw Error({"--network", 0},
                  "a controller network replays a motion: give --motion CLIP.vec");
    Controller controller = read_controllers(request.networks, rig);
    // A network of acceleration outputs tracks the motion: what it cannot follow is the motion's.
    std::unique_ptr<ActivationSource> network = with_source(request.motion, [&] {
      return std::make_unique<ControllerSource>(std::move(controller), motion, rig,
                                                request.drive.model, root_poses);
    });
    return std::make_unique<CheckedNetworkSource>(
        std::move(network), rig,
        request.networks.size() == 1 ? request.networks.front() : "--network");
  }
  if (!request.activations.empty()) {
    const CoordinateTable columns = read_mot_file(request.activations).table;
    auto curves = muscle_curves(rig, columns, MuscleTableKind::Activation);
    if (request.drive.model == MuscleModel::Native) check_every_muscle(rig, columns, curves);
    auto table =
        std::make_unique<TableActivations>(static_cast<int>(rig.muscles.size()), std::move(curves));
    default_seconds = table->end_time();
    return table;
  }
  return std::make_unique<ConstantActivations>(rig, request.activate,
                                               SourceLocation{"--activate", 0});
}

// Whether a replay of the clip starts from its fit's first frame: with a fixed base, which places
// the rig's own joints above the chains (a wrist the muscles drive) where the chains' local frames
// (start_coordinates) cannot.
bool starts_from_fit(const SimulateRequest& request) {
  return request.base == BaseReference::Fixed && request.start == StartPose::Captured;
}

// The settings of the replay: physics, drive, frames, and the base and start a motion gives
// (`fit`: the motion fitted onto the rig, where it was).
SimulateSettings replay_settings(const SimulateRequest& request, const Rig& rig,
                                 const Motion& motion, const std::vector<IkFrame>& fit,
                                 const std::vector<Eigen::Isometry3d>& object_poses,
                                 double default_seconds, std::vector<std::string>& warnings) {
  SimulateSettings settings;
  settings.physics = request.physics;
  if (!settings.physics.frame_rate && motion.frame_time)
    settings.physics.frame_rate = 1 / *motion.frame_time;
  settings.drive = request.drive;
  if (!request.force_scale_curves.empty()) {
    settings.drive.force_scale_curves_source = {request.force_scale_curves, 0};
    for (auto& [muscle, curve] :
         read_muscle_curves(request.force_scale_curves, rig, MuscleTableKind::ForceScale)) {
      settings.drive.force_scale_curves.emplace_back(rig.muscles[muscle].name, std::move(curve));
    }
  }
  const double rate = settings.physics.rate();
  settings.frames = request.duration         ? frames_for(*request.duration, rate)
                    : !motion.frames.empty() ? static_cast<int>(motion.frames.size())
                                             : frames_for(default_seconds, rate);
  check_physics_steps(settings.frames, settings.physics.substeps);
  with_source(request.duration ? "--duration" : request.motion,
              [&] { check_replay_memory(rig, settings.frames); });
  settings.on_frame = request.on_frame;
  for (const std::string& push : request.pushes) settings.pushes.push_back(parse_push(push, rig));
  if (!(request.object_mass_scale > 0 && std::isfinite(request.object_mass_scale)))
    throw Error({"--object-mass-scale", 0}, "the scale must be positive and finite");
  settings.object_mass_scale = request.object_mass_scale;
  settings.physics.model_contacts = !request.object_motion.empty();
  for (const Push& push : settings.pushes) {
    if (push.body == kObjectBody && request.object_motion.empty())
      throw Error({"--push", 0}, "a push on the object needs the object: give --object-motion");
  }
  if (!object_poses.empty()) settings.object_start = object_poses.front();
  if (motion.frames.empty()) return settings;
  if (request.base != BaseReference::Fixed) {
    settings.base_poses = with_source(
        request.motion, [&] { return base_poses_from_motion(rig, motion, request.base); });
    if (static_cast<int>(settings.base_poses.size()) < settings.frames) {
      throw Error({request.motion, 0},
                  "the motion has " + std::to_string(settings.base_poses.size()) +
                      " frames, fewer than the " + std::to_string(settings.frames) + " asked for");
    }
    settings.base_poses.resize(settings.frames);
  }
  if (request.hold_capture) {
    const double frame_time = frame_time_or_default(motion.frame_time);
    settings.held_joints =
        [curves = captured_coordinate_curves(rig, fit, frame_time, request.tracker.cutoff_hz)](
            double elapsed, Eigen::VectorXd& q, Eigen::VectorXd& v) {
          q.resize(static_cast<Eigen::Index>(curves.size()));
          v.resize(q.size());
          for (std::size_t i = 0; i < curves.size(); ++i) {
            q[static_cast<Eigen::Index>(i)] = curves[i].value(elapsed);
            v[static_cast<Eigen::Index>(i)] = curves[i].rate(elapsed);
          }
        };
  }
  if (starts_from_fit(request) && !fit.empty()) {
    settings.start_positions = fitted_coordinates(rig, fit.front());
  } else {
    try {
      settings.start_positions = start_coordinates(rig, motion.frames.front(), request.start);
    } catch (const Error& e) {
      throw Error({request.motion, 0},
                  std::string(e.what()) + " (--start rest replays it from the rest pose)");
    }
  }
  for (const std::string& warning : with_source(request.motion, [&] {
         return check_capture_on_rig(rig, motion, request.start, request.motion, kFitHint);
       })) {
    warnings.push_back(warning);
  }
  return settings;
}

TrackerSummary tracker_summary(const std::vector<TrackedFrame>& frames) {
  TrackerSummary summary;
  double needed = 0, unmet = 0, saturated = 0;
  for (const TrackedFrame& frame : frames) {
    needed += frame.needed_torque * frame.needed_torque;
    unmet += frame.unmet_torque * frame.unmet_torque;
    saturated += frame.saturated;
    summary.frames_unmet += frame.unmet_torque > 0.1 * frame.needed_torque;
  }
  summary.frames = static_cast<int>(frames.size());
  summary.needed_torque_rms = std::sqrt(needed / static_cast<double>(frames.size()));
  summary.unmet_torque_rms = std::sqrt(unmet / static_cast<double>(frames.size()));
  summary.saturated_mean = saturated / static_cast<double>(frames.size());
  return summary;
}

// The tracker's frames as a table: needed and unmet torque (N·m), muscles at 1 and at 0, and
// `with_object` the hand's contacts with the object.
CoordinateTable tracker_table(const std::vector<double>& times,
                              const std::vector<TrackedFrame>& frames, bool with_object) {
  CoordinateTable table;
  table.columns = {"needed_torque", "unmet_torque", "saturated", "idle"};
  if (with_object) table.columns.push_back("object_contacts");
  for (std::size_t f = 0; f < frames.size(); ++f) {
    table.times.push_back(times[f]);
    table.rows.push_back({frames[f].needed_torque, frames[f].unmet_torque,
                          static_cast<double>(frames[f].saturated),
                          static_cast<double>(frames[f].idle)});
    if (with_object) table.rows.back().push_back(frames[f].object_contacts);
  }
  return table;
}

// `fit`: the motion fitted onto the rig (fit_rig_to_capture), its root where the replay holds it.
// The first frame (from 0) a push acts in, where there is one.
std::optional<int> first_push_frame(const SimulateSettings& settings) {
  std::optional<int> first;
  for (const Push& push : settings.pushes) {
    const int frame = static_cast<int>(std::ceil(push.time * settings.physics.rate()));
    first = std::min(first.value_or(frame), frame);
  }
  return first;
}

// The rig's chains at the fit of the motion (what it can reach), frame by frame.
Motion fitted_motion(const Rig& rig, const std::vector<IkFrame>& fit, const Motion& motion,
                     const std::vector<std::vector<std::string>>& chains,
                     const std::string& motion_path) {
  std::vector<RigPose> poses;
  for (const IkFrame& frame : fit) poses.push_back(fitted_pose(rig, frame));
  return rig_poses_to_vectors(rig, poses, motion.frame_time, chains, motion_path);
}

// The frames of `motion` from `first` on.
Motion frames_from(const Motion& motion, int first) {
  Motion part = motion;
  part.frames.erase(part.frames.begin(), part.frames.begin() + first);
  return part;
}

// `object`: the object's error, where the replay held one; `push_frame`: where a push began.
std::string tracking_report(const Rig& rig, const Motion& motion, const Motion& replayed,
                            const std::vector<std::vector<std::string>>& chains,
                            const std::vector<IkFrame>& fit, const std::string& motion_path,
                            const Replay& replay, const std::vector<TrackedFrame>& tracked,
                            const std::optional<ObjectError>& object,
                            std::optional<int> push_frame) {
  if (motion.frames.size() != replayed.frames.size()) {
    throw Error({"--report", 0},
                "the report compares the replay with --motion frame by frame: give --motion, "
                "and no --duration or --frame-rate that change its frames");
  }
  std::vector<std::vector<VectorChain>> simulated;
  for (const MotionFrame& frame : replayed.frames) simulated.push_back(frame.chains);
  std::vector<std::string> ends;
  for (const std::vector<std::string>& chain : chains) ends.push_back(chain_end_name(rig, chain));
  TrackingError error = with_source(motion_path, [&] { return tracking_error(motion, simulated); });
  error.mean_activation = mean_activation(replay.activations);
  if (!tracked.empty()) error.tracker = tracker_summary(tracked);
  error.object = object;
  // From the frame before the push: tracking_error leaves its first frame out (the start).
  const int frames = static_cast<int>(motion.frames.size());
  if (push_frame && *push_frame >= 1 && *push_frame + 1 < frames) {
    std::vector<std::vector<VectorChain>> after(simulated.begin() + *push_frame - 1,
                                                simulated.end());
    error.fingertip_after_push_mm =
        tracking_error(frames_from(motion, *push_frame - 1), after).fingertip_rms_mm;
  }
  const Motion fitted = fitted_motion(rig, fit, motion, chains, motion_path);
  error.reachable =
      with_source(motion_path, [&] { return reachable_error(motion, fitted, simulated); });
  return format_tracking_report(error, chains, ends, static_cast<int>(replayed.frames.size()),
                                std::filesystem::path(motion_path).filename().string());
}

}  // namespace

SimulateResult simulate_rig(const SimulateRequest& request) {
  const Rig rig = read_rig_file(request.rig);
  if (request.drive.model == MuscleModel::Native) {
    with_source(request.rig, [&] { check_model_muscles(rig); });
    check_native_drive(request.drive, !request.force_scale_curves.empty());
  }
  if (!request.tip_path.empty() && rig.end_effectors.empty()) {
    throw Error({request.rig, 0}, "the rig has no end effector: no tip path to write");
  }
  SimulateResult result;
  Motion motion;
  if (!request.motion.empty()) {
    VecFile file = read_vec_file(request.motion);
    result.warnings = file.warnings;
    motion = std::move(file.motion);
  }
  const std::vector<std::vector<std::string>> chains =
      request.chains.empty() ? with_source(request.rig, [&] { return end_effector_chains(rig); })
                             : request.chains;
  // Where the replay holds the rig's root, frame by frame, for the fit and the networks' inputs.
  const std::vector<Eigen::Isometry3d> root_poses = with_source(request.motion, [&] {
    return motion.frames.empty() ? std::vector<Eigen::Isometry3d>{}
                                 : replay_base_poses(rig, motion, request.base);
  });
  // The motion fitted onto the rig, once, its root held where the replay puts it: the tracker
  // follows it (through the rig's own chains) and the report measures what the replay can
  // reach (through the chains it compares).
  std::vector<IkFrame> fit;
  const bool follows_fit = request.track || request.hold_capture;
  if (motion.frames.size() >= 2 && (follows_fit || !request.report.empty() ||
                                    !request.tracking_plot.empty() || starts_from_fit(request))) {
    const std::vector<std::vector<std::string>> fit_chains =
        follows_fit ? end_effector_chains(rig) : chains;
    fit = with_source(request.motion, [&] {
      return fit_rig_to_capture(rig, motion, fit_chains, request.motion, root_poses);
    });
  }
  std::vector<Eigen::Isometry3d> object_poses;
  if (!request.object_motion.empty()) {
    if (motion.frames.empty() && rig.object)
      throw Error({request.object_motion, 0}, "an object motion goes with its clip: give --motion");
    object_poses =
        read_object_motion(request.object_motion, rig, static_cast<int>(motion.frames.size()),
                           frame_time_or_default(motion.frame_time));
  }
  double default_seconds = 1;
  std::unique_ptr<ActivationSource> source =
      activation_source(request, rig, motion, fit, root_poses, object_poses, default_seconds);
  const SimulateSettings settings =
      replay_settings(request, rig, motion, fit, object_poses, default_seconds, result.warnings);
  result.replay = with_source(request.rig, [&] { return simulate(rig, *source, settings); });
  if (const auto* tracker = dynamic_cast<const MuscleTracker*>(source.get()))
    result.tracked = tracker->frames();
  const Replay& replay = result.replay;

  // Every output is made before any is written: a failure leaves none behind.
  const Motion replayed = replay_vectors(rig, replay, chains, "--chain");
  result.files.push_back({request.output, format_vec(replayed, request.output_unit)});
  const std::optional<int> push_frame = first_push_frame(settings);
  std::optional<ObjectError> object;
  if (!object_poses.empty()) {
    object_poses.resize(replay.object_X_WO.size());
    const Eigen::Vector3d up = rig.gravity.norm() > 0 ? Eigen::Vector3d(-rig.gravity.normalized())
                                                      : Eigen::Vector3d::UnitZ();
    object = object_error(object_poses, replay.object_X_WO, push_frame, up);
  }
  if (!request.report.empty()) {
    result.files.push_back(
        {request.report, tracking_report(rig, motion, replayed, chains, fit, request.motion, replay,
                                         result.tracked, object, push_frame)});
  }
  if (!request.tracking_plot.empty()) {
    if (motion.frames.size() != replayed.frames.size())
      throw Error({"--tracking-plot", 0},
                  "the tracking plot compares the replay with --motion frame by frame: give "
                  "--motion, and no --duration or --frame-rate that change its frames");
    std::vector<std::string> bends;
    for (const std::vector<std::string>& chain : chains)
      bends.insert(bends.end(), chain.begin() + std::min<std::size_t>(1, chain.size()),
                   chain.end());
    std::vector<double> object_mm;
    for (std::size_t f = 0; f < replay.object_X_WO.size() && f < object_poses.size(); ++f)
      object_mm.push_back(
          (replay.object_X_WO[f].translation() - object_poses[f].translation()).norm() * 1e3);
    const Motion reachable =
        fit.empty() ? Motion{} : fitted_motion(rig, fit, motion, chains, request.motion);
    result.files.push_back(
        {request.tracking_plot, format_svg_plot(tracking_plot(
                                    "Tracking of " + rig.name + ": " +
                                        std::filesystem::path(request.motion).filename().string(),
                                    motion, replayed, reachable, bends, replay.times, object_mm))});
  }
  if (!request.bvh.empty())
    result.files.push_back({request.bvh, format_bvh(replay_skeleton(rig, replay))});
  if (!request.gltf.empty()) {
    MeshAnimation animation = rig_mesh_animation(rig, replay.times, replay.X_WB);
    if (!request.no_ghost) add_capture_ghost(animation, motion);
    if (!replay.object_X_WO.empty())
      add_object(animation, rig, replay.object_X_WO,
                 request.no_ghost ? std::vector<Eigen::Isometry3d>{} : object_poses);
    result.files.push_back({request.gltf, format_glb(animation)});
  }
  if (!request.activations_out.empty()) {
    // The native model's are the excitations, a column per actuator named as in the model.
    const CoordinateTable table =
        muscle_table(rig, replay.times, replay.activations,
                     request.drive.model == MuscleModel::Native ? MuscleTableKind::Excitation
                                                                : MuscleTableKind::Activation);
    result.files.push_back({request.activations_out, format_mot(table, rig.name + "_activations")});
  }
  if (!request.plot.empty()) {
    std::vector<std::string> names;
    for (const Muscle& muscle : rig.muscles) names.push_back(muscle.name);
    const TimePlot plot = plot_of_columns("Muscle activations of " + rig.name, names, replay.times,
                                          replay.activations);
    result.files.push_back({request.plot, format_svg_plot(plot)});
  }
  if (!request.track_log.empty()) {
    if (result.tracked.empty()) throw Error({"--track-log", 0}, "the tracker's log needs --track");
    result.files.push_back(
        {request.track_log,
         format_mot(tracker_table(replay.times, result.tracked, !object_poses.empty()),
                    rig.name + "_tracker")});
  }
  if (!request.object_out.empty()) {
    if (object_poses.empty())
      throw Error({"--object-out", 0},
                  "the object's replay needs the object: give --object-motion");
    result.files.push_back(
        {request.object_out,
         format_mot(object_motion_table(*rig.object, replay.times, replay.object_X_WO),
                    rig.object->name + " object")});
  }
  if (!request.coordinates_out.empty()) {
    result.files.push_back({request.coordinates_out,
                            format_mot(coordinate_table(rig, replay.times, replay.joint_positions),
                                       rig.name + "_coordinates")});
  }
  if (!request.tip_path.empty()) {
    std::vector<std::string> names;
    for (const EndEffector& end : rig.end_effectors) names.push_back(end.name);
    result.files.push_back({request.tip_path, format_tip_path(replay.times, replay.tip_W, names)});
  }
  return result;
}

}  // namespace sinew
