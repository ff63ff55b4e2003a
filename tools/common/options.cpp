#include "tools/common/options.h"

#include <charconv>
#include <cmath>
#include <iostream>
#include <limits>

#include "formats/joint_map.h"
#include "formats/numbers.h"
#include "formats/option_text.h"

namespace sinew {
namespace {

// A finite number within [low, high] ("what" names the set in messages, "name" in --help).
CLI::Validator finite_in(double low, double high, const std::string& what,
                         const std::string& name) {
  return CLI::Validator(
      [low, high, what](std::string& text) -> std::string {
        const std::optional<double> value = parse_double(text);
        return value && *value >= low && *value <= high ? "" : "'" + text + "' is not " + what;
      },
      name);
}

// An option naming one of `names`, parsed into `value` by `parse`.
template <class Enum, class Parse>
CLI::Option* add_choice(CLI::App& app, const std::string& name, Enum& value,
                        const std::vector<std::string>& names, Parse parse, const std::string& help,
                        const std::string& current) {
  return app
      .add_option_function<std::string>(
          name, [&value, parse](const std::string& text) { parse(text, value); }, help)
      ->check(CLI::IsMember(names))
      ->default_str(current);
}

// "K" (every muscle) or "NAME=K" (one), K finite and ≥ 0.
MuscleValue parse_muscle_value(const std::string& text, const std::string& option) {
  if (text.find('=') == std::string::npos) {
    const std::optional<double> value = parse_double(text);
    if (!value || *value < 0)
      throw CLI::ValidationError(option, "'" + text + "' is not a number ≥ 0 or NAME=NUMBER");
    return {"", *value};
  }
  try {
    const NamedNumber named = parse_named_number(text, {option, 0});
    if (named.value < 0)
      throw CLI::ValidationError(option, "'" + text + "': the number must be ≥ 0");
    return {named.name, named.value};
  } catch (const Error& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

CLI::Option* add_muscle_values(CLI::App& app, const std::string& name,
                               std::vector<MuscleValue>& values, const std::string& help) {
  return app.add_option_function<std::vector<std::string>>(
      name,
      [&values, name](const std::vector<std::string>& texts) {
        values.clear();
        for (const std::string& text : texts) values.push_back(parse_muscle_value(text, name));
      },
      help);
}

}  // namespace

CLI::Validator finite() {
  return finite_in(std::numeric_limits<double>::lowest(), std::numeric_limits<double>::max(),
                   "a finite number", "FINITE");
}

CLI::Validator non_negative() {
  return finite_in(0, std::numeric_limits<double>::max(), "a finite number ≥ 0", "NONNEGATIVE");
}

CLI::Validator positive() {
  return finite_in(std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                   "a positive finite number", "POSITIVE");
}

// A bound as a person writes it: 100000 and 0.001, not 1e+05 and 1e-03.
std::string bound_text(double value) {
  const double size = std::abs(value);
  if (size != 0 && (size < 1e-4 || size >= 1e15)) return format_double(value);
  char text[64];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed).ptr;
  return std::string(text, end);
}

CLI::Validator within(double low, double high) {
  const std::string from = bound_text(low), to = bound_text(high);
  return finite_in(low, high, "a number from " + from + " to " + to, "[" + from + ", " + to + "]");
}

CLI::Validator whole_within(long long low, long long high) {
  const bool unbounded = high == std::numeric_limits<int>::max();
  const std::string from = std::to_string(low), to = std::to_string(high);
  const std::string range = unbounded ? "≥ " + from : "from " + from + " to " + to;
  return CLI::Validator(
      [low, high, range](std::string& text) -> std::string {
        const std::optional<long long> value = parse_integer(text);
        return value && *value >= low && *value <= high
                   ? ""
                   : "'" + text + "' is not a whole number " + range;
      },
      unbounded ? ">= " + from : "[" + from + ", " + to + "]");
}

CLI::Option* add_input_unit(CLI::App& app, std::optional<std::string>& unit) {
  return app
      .add_option("--input-unit", unit,
                  "length unit of the inputs' numbers: m, cm or mm (default: what the file "
                  "declares, else its "
                  "format's: cm for .bdy, .jnt/.mus/.end, BVH, FBX and .vec (Maya's and the "
                  "thesis's unit), m for "
                  "glTF, OBJ/OFF/PLY/STL, MJCF and .mot)")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
}

CLI::Option* add_output_unit(CLI::App& app, std::string& unit) {
  return app
      .add_option("--output-unit", unit, "length unit of the vector chains written: m, cm or mm")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
}

CLI::Option* add_frame_rate(CLI::App& app, std::optional<double>& rate) {
  return app
      .add_option("--frame-rate", rate,
                  "frames per second of the motion made (default: the input's; mocap-to-vectors "
                  "resamples to it, "
                  "slerping rotations, and samples glTF and FBX curves at 30 without it; simulate: "
                  "its --motion's, "
                  "else 30)")
      ->check(positive());
}

CLI::Option* add_muscle_model(CLI::App& app, MuscleModel& model) {
  // The choices are in the text: CLI11 would print them after the type as one long word.
  return app
      .add_option_function<std::string>(
          "--muscle-model",
          [&model](const std::string& text) { model = *parse_muscle_model(text); },
          "muscle force model: via-point (tension along the path, equal and opposite, each tendon "
          "held at its rest moment arm where it crosses a joint), straight (the same with straight "
          "segments only), wrapped (wrapped over the joints as MuJoCo wraps rig-import's MJCF "
          "export: no pulley on a bend's concave side), thesis (eq. 4.12) or native (an MJCF "
          "rig's own muscles, computed by MuJoCo: activation dynamics, force-length-velocity, the "
          "model's tendons; driven by excitations)")
      ->check(CLI::IsMember(muscle_model_names()).description(""))
      ->type_name("MODEL")
      ->default_str(muscle_model_name(model));
}

CLI::Option* add_force_options(CLI::App& app, ForceOptions& options) {
  CLI::Option* force = add_muscle_values(
      app, "--force", options.forces,
      "force magnitude F of the muscles, newtons: F for every muscle, or NAME=F for one muscle "
      "(group, MJCF actuator) (repeatable; default: each muscle's own: the rig's, or for "
      "rig-import the input's)");
  add_muscle_values(app, "--force-scale", options.force_scales,
                    "factor on the muscles' forces: K for every muscle, or NAME=K for one, on top "
                    "of K (repeatable)");
  return force;
}

void set_drive_forces(const ForceOptions& options, MuscleDriveSettings& drive) {
  drive.force = every_muscle(options.forces);
  drive.forces = each_muscle(options.forces);
  drive.force_scale = every_muscle(options.force_scales).value_or(1);
  drive.force_scales = each_muscle(options.force_scales);
  drive.forces_source = {"--force", 0};
  drive.force_scales_source = {"--force-scale", 0};
}

void add_base_and_start(CLI::App& app, BaseReference& base, StartPose& start) {
  add_choice(
      app, "--base", base, base_reference_names(),
      [](const std::string& text, BaseReference& value) { parse_base_reference(text, value); },
      "how the motion's first chain moves the kinematic base: first-frame (it starts at rest and "
      "follows the "
      "capture's changes: a capture of another skeleton) or rig-rest (the capture is this rig's "
      "own, mocap-to-vectors "
      "--rig: the base goes where the capture has it) or fixed (it stays at rest: a root welded to "
      "the world, the capture's wrist the rig's own joints)",
      base_reference_name(base));
  add_choice(
      app, "--start", start, start_pose_names(),
      [](const std::string& text, StartPose& value) { parse_start_pose(text, value); },
      "where a replay of a motion starts: captured (at rest in the clip's first pose: the rig's "
      "joint angles whose "
      "chain points as the clip's first frame does) or rest (the rig's rest pose)",
      start_pose_name(start));
}

CLI::Option* add_substeps(CLI::App& app, int& substeps) {
  return app.add_option("--substeps", substeps, "physics steps per frame")
      ->check(whole_within(1, 100000));
}

CLI::Option* add_constraints(CLI::App& app, Constraints& constraints) {
  return add_choice(
      app, "--constraints", constraints, constraints_names(),
      [](const std::string& text, Constraints& value) { parse_constraints(text, value); },
      "how the engine holds the joint limits: sinew (near-hard limits, projected Gauss-Seidel) or "
      "mujoco (MuJoCo's own defaults, as a model that sets none: Newton, soft limits; MyoHand as "
      "shipped)",
      constraints_name(constraints));
}

CLI::Option* add_pose_space(CLI::App& app, std::optional<PoseSpace>& space) {
  return app
      .add_option_function<std::string>(
          "--pose-space",
          [&space](const std::string& text) {
            PoseSpace parsed = PoseSpace::Global;
            if (parse_pose_space(text, parsed)) {
              space = parsed;
            } else {
              space.reset();  // auto
            }
          },
          "the frame poses are measured in: root-frame (each chain's root frame, its "
          "<rootframe>), root-vector (the basis of the chain's root vector), global (the world), "
          "or auto (root-frame where the motions carry root frames, else root-vector)")
      ->check(CLI::IsMember({"auto", "root-frame", "root-vector", "global"}))
      ->default_str(space ? pose_space_name(*space) : "auto");
}

CLI::Option* add_seed(CLI::App& app, std::uint64_t& seed) {
  // Read here rather than by CLI11, whose conversion clamps a number past 2^64 - 1 to it.
  return app
      .add_option_function<std::string>(
          "--seed",
          [&seed](const std::string& text) {
            const char* end = text.data() + text.size();
            const auto [stop, error] = std::from_chars(text.data(), end, seed);
            if (error == std::errc::result_out_of_range)
              throw CLI::ValidationError("--seed", text + " is past 2^64 - 1");
            if (error != std::errc() || stop != end)
              throw CLI::ValidationError("--seed", "'" + text + "' is not a whole number");
          },
          "random seed (0 to 2^64 - 1): the same seed gives the same run")
      ->type_name("UINT")
      ->default_str(std::to_string(seed));
}

CLI::Option* add_quiet(CLI::App& app, bool& quiet) {
  return app.add_flag("-q,--quiet", quiet, "no progress line on the terminal, and no summary");
}

CLI::Option* add_chains(CLI::App& app, std::vector<std::vector<std::string>>& chains) {
  return app.add_option_function<std::vector<std::string>>(
      "--chain",
      [&chains](const std::vector<std::string>& texts) {
        chains.clear();
        for (const std::string& text : texts) {
          try {
            chains.push_back(parse_joint_list(text, "--chain"));
          } catch (const Error& e) {
            throw CLI::ValidationError("--chain", e.what());
          }
        }
      },
      "joints of one chain, root first, comma-separated (repeatable); the last vector ends at the "
      "last joint's End "
      "Site or end effector where it has one (simulate's default: per end effector the chain from "
      "its linkID joint)");
}

void add_hull_options(CLI::App& app, double& density, std::optional<int>& max_vertices) {
  // Bounded where no solid is (osmium, the densest, is 22,590 kg/m³): a density past it is a
  // unit typed wrong, and gave absurd but finite masses (1e308: 1.7e307 kg).
  app.add_option("--density", density,
                 "density of the bones' hulls, kg/m³ (bone: about 1900; at most 100000)")
      ->check(within(1e-3, 1e5));
  app.add_option("--max-vertices", max_vertices,
                 "hulls of at most N vertices that still enclose every input point (the exact hull "
                 "when it has no "
                 "more); mass properties stay those of the exact hull (default: no limit)")
      ->check(whole_within(4));
}

CLI::Option* add_report(CLI::App& app, std::string& path) {
  return app.add_option(
      "--report", path,
      "also a plain-text report of the run (formats/reports.md; rig-import: what the import kept, "
      "left out and moved; simulate: how closely the replay tracks --motion)");
}

CLI::Option* add_plot(CLI::App& app, std::string& path) {
  return app.add_option("--plot", path,
                        "also a plot of the run (.svg; simulate: each muscle's activation over "
                        "time; train-controller: "
                        "the fitness over the generations)");
}

void add_tracker_options(CLI::App& app, TrackerSettings& tracker) {
  app.add_option("--track-kp", tracker.kp, "the tracker's position gain Kp, 1/s²")
      ->check(non_negative());
  app.add_option("--track-kd", tracker.kd, "the tracker's rate gain Kd, 1/s")
      ->check(non_negative());
  app.add_option("--track-weight", tracker.torque_weight,
                 "the tracker's weight w of the torque it misses against the effort Σ a², 1/(N·m)²")
      ->check(positive());
  app.add_option("--track-cutoff", tracker.cutoff_hz,
                 "the cutoff of the smoothing spline through the motion's joint angles, Hz")
      ->check(positive());
}

void add_grip_options(CLI::App& app, TrackerSettings& tracker) {
  add_choice(
      app, "--contact-term", tracker.contact_term, contact_term_names(),
      [](const std::string& text, ContactTerm& value) { parse_contact_term(text, value); },
      "with --object-motion, what the tracker's muscles give for the object's contacts: none (the "
      "captured fingers alone), reaction (the contacts' last torques on the joints given back) or "
      "grip (the force the object needs to follow its path, shared among the hand's contacts "
      "within friction cones, plus a squeeze)",
      contact_term_name(tracker.contact_term));
  app.add_option("--grip-squeeze", tracker.grip.squeeze,
                 "with --contact-term grip: the push along each contact's normal, N")
      ->check(non_negative());
}

namespace {

// The warning an old spelling gives, naming the tool (the root app: a subcommand's parent).
std::string old_spelling_warning(const CLI::App& app, const std::string& old,
                                 const std::string& current) {
  const CLI::App* root = &app;
  while (root->get_parent()) root = root->get_parent();
  return root->get_name() + ": warning: " + old + " is the old spelling of " + current +
         ", which it stays for one release\n";
}

}  // namespace

void add_old_spelling(CLI::App& app, const std::string& old, CLI::Option* current) {
  const std::string warning = old_spelling_warning(app, old, current->get_name());
  app.add_option_function<std::vector<std::string>>(
         old,
         [current, warning](const std::vector<std::string>& values) {
           std::cerr << warning;
           for (const std::string& value : values) current->add_result(value);
           current->run_callback();
         },
         "old spelling of " + current->get_name())
      ->group("");  // hidden from --help
}

std::string why_unit_is_gone(const std::string& instead) {
  return "it meant the inputs' length unit in some tools and the output's in one: give " + instead;
}

void add_gone_spelling(CLI::App& app, const std::string& old, const std::string& why) {
  app.add_option_function<std::vector<std::string>>(
         old,
         [old, why](const std::vector<std::string>&) {
           throw CLI::ValidationError(old, "is gone: " + why);
         },
         "gone")
      ->group("");
}

void add_old_flag(CLI::App& app, const std::string& old, CLI::Option* current,
                  const std::string& value) {
  const std::string warning = old_spelling_warning(app, old, current->get_name() + " " + value);
  app.add_flag_callback(
         old,
         [current, warning, value] {
           std::cerr << warning;
           current->add_result(value);
           current->run_callback();
         },
         "old spelling of " + current->get_name() + " " + value)
      ->group("");
}

std::optional<double> every_muscle(const std::vector<MuscleValue>& values) {
  std::optional<double> every;
  for (const MuscleValue& value : values) {
    if (value.muscle.empty()) every = value.value;
  }
  return every;
}

std::vector<std::pair<std::string, double>> each_muscle(const std::vector<MuscleValue>& values) {
  std::vector<std::pair<std::string, double>> each;
  for (const MuscleValue& value : values) {
    if (!value.muscle.empty()) each.emplace_back(value.muscle, value.value);
  }
  return each;
}

}  // namespace sinew
