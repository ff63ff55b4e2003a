#include "tools/common/simulate_command.h"

#include "formats/option_text.h"

namespace sinew::simulate_command {

void Configure(CLI::App& app, Args& args) {
  SimulateRequest& r = args.request;
  FileRoles& files = args.files;
  files.input(app.add_option("rig", r.rig, "rig file (.rig, rig-import's output)"))->required();
  CLI::Option_group* drive =
      app.add_option_group("Muscle drive", "what activates the muscles: exactly one of");
  files.input(drive->add_option(
      "--activations", r.activations,
      "activation table (.sto: time, then a <muscle>.activation column per muscle; what "
      "--activations-out writes)"));
  drive->add_option("--activate", args.activate,
                    "NAME=a: a muscle held at activation a (repeatable)");
  files.input(drive->add_option(
      "--network", r.networks,
      "controller network (.net; needs --motion); repeatable: each file's chains follow those of "
      "the "
      "files before it (five one-finger networks drive a five-chain motion's chains 0-4 in order), "
      "its muscles by name"));
  drive->add_flag("--track", r.track,
                  "computed muscle control (needs --motion): each frame, the activations of least "
                  "effort whose tendons give the joint torques (inverse dynamics) that take the "
                  "rig towards the motion's joint angles (fitted onto the rig)");
  drive->add_flag("--hold-capture", r.hold_capture,
                  "no muscles: every joint held to the motion (needs --motion; fitted onto the "
                  "rig and smoothed as --track's target) at every physics step, its coordinates "
                  "and rates put in place; with --object-motion the object moves by gravity and "
                  "the held hand's contacts alone (a grasp's captured pose held rigidly)");
  drive->require_option(1);
  add_tracker_options(app, r.tracker);
  add_grip_options(app, r.tracker);
  files.output(app.add_option(
      "--track-log", r.track_log,
      "also the tracker's frames (.sto: the torque needed and unmet, N·m; the muscles at "
      "activation 1 and at 0)"));
  files.input(app.add_option("--motion", r.motion,
                             "motion (.vec): its frames and frame time, and its base, which "
                             "moves the rig's kinematic root"));
  files
      .output(app.add_option("-o,--output", r.output,
                             "replayed motion as vector chains (.vec) ('-': standard output)"))
      ->required();
  files.output(add_report(app, r.report));
  add_base_and_start(app, r.base, r.start);
  files.output(
      app.add_option("--bvh", r.bvh, "also the replay on the rig's skeleton (.bvh, centimetres)"));
  files.output(app.add_option(
      "--gltf", r.gltf,
      "also the replay for any glTF viewer (.glb): the rig's hulls on its skeleton, and with "
      "--motion the captured pose beside it as a translucent ghost"));
  app.add_flag("--no-ghost", r.no_ghost, "with --gltf and --motion: leave the captured pose out");
  files.output(app.add_option("--activations-out", r.activations_out,
                              "also the activations per frame (.sto)"));
  files.output(add_plot(app, r.plot));
  files.output(app.add_option(
      "--tracking-plot", r.tracking_plot,
      "also the replay against its capture over time (.svg; needs --motion): per joint bend the "
      "captured and the replayed angle (and what the rig can reach, where it differs), then the "
      "fingertips' error, and with --object-motion the object's"));
  files.output(app.add_option(
      "--coordinates-out", r.coordinates_out,
      "also the replay's joint coordinates per frame (.mot, radians; columns JOINT_AXIS, or JOINT "
      "for a joint of one axis: an MJCF rig's are the model's joint names)"));
  files.output(app.add_option("--tip-path", r.tip_path,
                              "also every end effector's position per frame (.csv)"));
  app.add_option(
         "--duration", r.duration,
         "seconds to simulate (default: the motion's length, else the table's last time, else 1); "
         "a replay may take 8 GiB of memory at most (about 1.6 million frames of a finger, 300,000 "
         "of a whole hand), and is refused before it starts past that")
      ->check(positive());
  add_frame_rate(app, r.physics.frame_rate);
  add_substeps(app, r.physics.substeps);
  add_constraints(app, r.physics.constraints);
  add_old_spelling(app, "--model", add_muscle_model(app, r.drive.model));
  add_force_options(app, args.forces);
  files.input(app.add_option(
      "--force-scale-curves", r.force_scale_curves,
      "table (.sto) of force scales over time, a <muscle> column per muscle scaled (retiming)"));
  app.add_option("--disable", r.drive.disabled,
                 "a disconnected muscle: its activation is 0 (repeatable)");
  app.add_option("--noise", r.drive.noise,
                 "standard deviation of Gaussian noise on every activation, each frame")
      ->check(non_negative());
  add_seed(app, args.seed);
  app.add_flag("--no-gravity", args.no_gravity, "simulate without gravity");
  app.add_flag("--collisions", r.physics.collisions,
               "let the bones of the finger collide (those not joined to each other)");
  add_quiet(app, args.quiet);
  app.add_option("--armature", r.physics.armature, "inertia added to every joint coordinate, kg·m²")
      ->check(non_negative());
  files.input(app.add_option(
      "--object-motion", r.object_motion,
      "a grasp: the rig's object (rig-import mjcf --object) in the replay, from this captured "
      "motion's first pose (.sto: x y z qw qx qy qz per frame of --motion, make realdata's "
      "object/CLIP.sto), with the model's contacts; --report gains the object's error"));
  files.output(
      app.add_option("--object-out", r.object_out,
                     "also the replayed object's pose per frame (.sto, as --object-motion)"));
  app.add_option("--push", r.pushes,
                 "BODY:TIME:FX,FY,FZ:DURATION: a force (N, in the world) on a rig body or the "
                 "object, at its centre of mass, from TIME for DURATION s (repeatable)");
  app.add_option("--object-mass-scale", r.object_mass_scale,
                 "the object's mass and inertia times this (> 0)");
  add_chains(app, r.chains);
  add_output_unit(app, r.output_unit);
  add_gone_spelling(app, "--unit", why_unit_is_gone("--output-unit"));
}

void complete_request(Args& args) {
  SimulateRequest& request = args.request;
  for (const std::string& text : args.activate) {
    const NamedNumber number = parse_named_number(text, {"--activate", 0});
    request.activate.emplace_back(number.name, number.value);
  }
  request.physics.gravity = !args.no_gravity;
  set_drive_forces(args.forces, request.drive);
  request.drive.disabled_source = {"--disable", 0};
  request.drive.seed = args.seed;
}

}  // namespace sinew::simulate_command
